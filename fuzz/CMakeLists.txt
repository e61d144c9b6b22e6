# libFuzzer harnesses, one per input the library reads from outside (docs/reliability.md).
# `cmake -DCMAKE_CXX_COMPILER=clang++ -DHYBRIDCAT_FUZZ=ON`; fuzz/run.sh runs them.
# Each harness and the module that reads its input, so that building them builds no more.
set(_harnesses stream_csv:io labels_csv:io knowledge_json:io knowledge_store:io
               feedback:session perception:vision supervisor_api:server)
set(_targets)
foreach(_entry IN LISTS _harnesses)
  string(REPLACE ":" ";" _entry ${_entry})
  list(GET _entry 0 _name)
  list(GET _entry 1 _module)
  add_executable(fuzz_${_name} fuzz_${_name}.cpp)
  target_link_libraries(fuzz_${_name} PRIVATE hybridcat::${_module})
  list(APPEND _targets fuzz_${_name})
  target_link_options(fuzz_${_name} PRIVATE -fsanitize=fuzzer)
  hybridcat_set_warnings(fuzz_${_name})
endforeach()
# `cmake --build DIR --target fuzzers` builds the harnesses and only the modules they need.
add_custom_target(fuzzers DEPENDS ${_targets})
