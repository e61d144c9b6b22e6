# hybridcat_set_warnings(<target>): the project's warning set, errors with HYBRIDCAT_WERROR.
function(hybridcat_set_warnings target)
  if(MSVC)
    target_compile_options(${target} PRIVATE /W4 $<$<BOOL:${HYBRIDCAT_WERROR}>:/WX>)
  else()
    target_compile_options(${target} PRIVATE
      -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wnon-virtual-dtor
      -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wdouble-promotion
      -Wimplicit-fallthrough
      $<$<BOOL:${HYBRIDCAT_WERROR}>:-Werror>)
  endif()
endfunction()
