# The build refuses a wrong-way include. For every module and every module it must not see,
# a one-line source that includes a header of the other is compiled as part of the first
# module would be, and the test passes only if the compiler stops at that include because the
# header cannot be found. A control per module compiles an include of every module it may see,
# so these tests would also fail if the include roots hid everything.

get_property(_modules GLOBAL PROPERTY HYBRIDCAT_MODULES)
set(_probe_dir ${CMAKE_CURRENT_BINARY_DIR}/probes)

function(_hybridcat_first_header module out)
  file(GLOB_RECURSE headers RELATIVE ${PROJECT_SOURCE_DIR}/include
       ${PROJECT_SOURCE_DIR}/include/hybridcat/${module}/*.h)
  list(SORT headers)
  list(GET headers 0 first)
  set(${out} ${first} PARENT_SCOPE)
endfunction()

# Compiles <source> with the usage requirements of hybridcat::<module>; the test builds it.
function(_hybridcat_add_probe name module source)
  add_library(${name} OBJECT EXCLUDE_FROM_ALL ${source})
  target_link_libraries(${name} PRIVATE hybridcat::${module})
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target ${name})
  # Probes share the build tree: one at a time.
  set_tests_properties(${name} PROPERTIES RESOURCE_LOCK hybridcat_build_tree LABELS architecture)
endfunction()

foreach(_module IN LISTS _modules)
  hybridcat_module_closure(${_module} _allowed)
  set(_control "")
  foreach(_other IN LISTS _modules)
    _hybridcat_first_header(${_other} _header)
    if(_other IN_LIST _allowed)
      string(APPEND _control "#include \"${_header}\"\n")
    else()
      set(_source ${_probe_dir}/${_module}_includes_${_other}.cpp)
      file(CONFIGURE OUTPUT ${_source} CONTENT "#include \"${_header}\"\n")
      _hybridcat_add_probe(architecture_${_module}_must_not_include_${_other} ${_module} ${_source})
      set_tests_properties(architecture_${_module}_must_not_include_${_other} PROPERTIES
        PASS_REGULAR_EXPRESSION "${_header}.*(No such file|not found)")
    endif()
  endforeach()
  # No module may include the umbrella header.
  set(_source ${_probe_dir}/${_module}_includes_umbrella.cpp)
  file(CONFIGURE OUTPUT ${_source} CONTENT "#include \"hybridcat/hybridcat.h\"\n")
  _hybridcat_add_probe(architecture_${_module}_must_not_include_umbrella ${_module} ${_source})
  set_tests_properties(architecture_${_module}_must_not_include_umbrella PROPERTIES
    PASS_REGULAR_EXPRESSION "hybridcat/hybridcat.h.*(No such file|not found)")

  set(_source ${_probe_dir}/${_module}_control.cpp)
  file(CONFIGURE OUTPUT ${_source} CONTENT "${_control}")
  _hybridcat_add_probe(architecture_${_module}_sees_its_dependencies ${_module} ${_source})
endforeach()

# docs/images/modules.dot is the graph that the build declares; `cmake --build <dir> --target
# architecture_figure` rewrites it and its drawing when a module's dependencies change.
add_test(NAME architecture_figure_is_current
         COMMAND ${CMAKE_COMMAND} -E compare_files ${PROJECT_BINARY_DIR}/architecture/modules.dot
                 ${PROJECT_SOURCE_DIR}/docs/images/modules.dot)
set_tests_properties(architecture_figure_is_current PROPERTIES LABELS architecture)
