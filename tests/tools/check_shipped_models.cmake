# Retrains the perception models with the defaults and compares them with the shipped files.
# Arguments: CLI (hybridcat binary), MODELS (shipped models directory), OUT (scratch directory).
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${CLI} train --quiet --out ${OUT} RESULT_VARIABLE trained)
if(NOT trained EQUAL 0)
  message(FATAL_ERROR "hybridcat train failed (${trained})")
endif()
foreach(model color_mlp.yml shape_mlp.yml)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${MODELS}/${model} ${OUT}/${model}
                  RESULT_VARIABLE differs)
  if(NOT differs EQUAL 0)
    message(FATAL_ERROR "${model}: retrained model differs from the shipped one")
  endif()
endforeach()
