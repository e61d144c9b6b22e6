# The Python module `hybridcat`: a package folder (python/hybridcat, copied to the build tree)
# around the pybind11 extension `hybridcat._hybridcat`. The build tree's python/ folder is
# importable as it is (PYTHONPATH=build/python); `cmake --install` puts the package into the
# prefix's site directory (HYBRIDCAT_PYTHON_INSTALL_DIR).
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(hybridcat_python MODULE NO_EXTRAS
  src/module.cpp
  src/errors.cpp
  src/json_convert.cpp
  src/values.cpp
  src/views.cpp
  src/bind_options.cpp
  src/bind_learner.cpp
  src/bind_perception.cpp
  src/bind_session.cpp
  src/bind_sorting.cpp
  src/bind_wcst.cpp)
target_link_libraries(hybridcat_python PRIVATE hybridcat::hybridcat)
hybridcat_set_warnings(hybridcat_python)
set(_package_dir ${CMAKE_CURRENT_BINARY_DIR}/hybridcat)
set_target_properties(hybridcat_python PROPERTIES
  OUTPUT_NAME _hybridcat
  LIBRARY_OUTPUT_DIRECTORY ${_package_dir})

# The package's Python files and type stubs, copied whenever they change.
set(_package_files __init__.py __init__.pyi sorting.py sorting.pyi wcst.py wcst.pyi py.typed)
set(_copied)
foreach(_file IN LISTS _package_files)
  add_custom_command(OUTPUT ${_package_dir}/${_file}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/hybridcat/${_file}
            ${_package_dir}/${_file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hybridcat/${_file})
  list(APPEND _copied ${_package_dir}/${_file})
endforeach()
add_custom_target(hybridcat_python_package ALL DEPENDS ${_copied})
add_dependencies(hybridcat_python hybridcat_python_package)

# Where the package goes under the install prefix: the interpreter's own layout for that
# prefix (Debian: lib/python3.X/dist-packages, which /usr/local's Python searches).
if(NOT DEFINED HYBRIDCAT_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c
      "import sysconfig; p = sysconfig.get_path('platlib', vars={'platbase': '@', 'base': '@'}); p = p[2:]; print(p[6:] if p.startswith('local/') else p)"
    OUTPUT_VARIABLE _site OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
  set(HYBRIDCAT_PYTHON_INSTALL_DIR ${_site} CACHE STRING
      "Install directory of the Python package, relative to the prefix")
endif()
install(TARGETS hybridcat_python LIBRARY DESTINATION ${HYBRIDCAT_PYTHON_INSTALL_DIR}/hybridcat)
foreach(_file IN LISTS _package_files)
  install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/hybridcat/${_file}
          DESTINATION ${HYBRIDCAT_PYTHON_INSTALL_DIR}/hybridcat)
endforeach()

if(HYBRIDCAT_BUILD_TESTS AND TARGET hybridcat_cli)
  # The tests compare the module with the command-line tool.
  add_test(NAME python_bindings
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_bindings PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1;HYBRIDCAT_CLI=$<TARGET_FILE:hybridcat_cli>"
    TIMEOUT 600 LABELS python)
endif()
