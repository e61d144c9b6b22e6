# With HYBRIDCAT_SANITIZE every target in the build is instrumented with ASan and UBSan,
# and any UBSan report aborts so that tests fail instead of printing and passing.
# With HYBRIDCAT_FUZZ (clang only) the build is also instrumented for libFuzzer's coverage
# feedback, and fuzz/ builds one libFuzzer harness per input the library reads; the
# sanitizers come with it, so one build serves the sanitized tests and the fuzzers.
if(HYBRIDCAT_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "HYBRIDCAT_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
if(HYBRIDCAT_SANITIZE OR HYBRIDCAT_FUZZ)
  set(_hybridcat_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=all
                                -fno-omit-frame-pointer)
  add_compile_options(${_hybridcat_sanitize_flags})
  add_link_options(${_hybridcat_sanitize_flags})
endif()
if(HYBRIDCAT_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
