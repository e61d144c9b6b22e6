# With HYBRIDCAT_SANITIZE every target in the build is instrumented with ASan and UBSan,
# and any UBSan report aborts so that tests fail instead of printing and passing.
if(HYBRIDCAT_SANITIZE)
  set(_hybridcat_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=all
                                -fno-omit-frame-pointer)
  add_compile_options(${_hybridcat_sanitize_flags})
  add_link_options(${_hybridcat_sanitize_flags})
endif()
