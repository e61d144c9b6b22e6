cmake_minimum_required(VERSION 3.25)
project(hybridcat VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Online object categories and actions from rewards: a hybrid symbolic/subsymbolic learner")

option(HYBRIDCAT_BUILD_TESTS "Build the GoogleTest suites" ON)
option(HYBRIDCAT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(HYBRIDCAT_BUILD_TOOLS "Build the hybridcat command-line tool" ON)
option(HYBRIDCAT_BUILD_EXAMPLES "Build the example programs" ON)
option(HYBRIDCAT_WERROR "Treat compiler warnings as errors" OFF)
option(HYBRIDCAT_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HYBRIDCAT_FUZZ "Build the libFuzzer harnesses (clang), the library instrumented for them" OFF)

# The Python module, on by default where pybind11 and Python's headers are found. Not with the
# sanitizers: an instrumented extension needs their runtime loaded before the interpreter.
set(_hybridcat_python_default OFF)
if(NOT HYBRIDCAT_SANITIZE AND NOT HYBRIDCAT_FUZZ)
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  if(Python3_Development.Module_FOUND)
    find_package(pybind11 CONFIG QUIET)
    if(pybind11_FOUND)
      set(_hybridcat_python_default ON)
    endif()
  endif()
endif()
option(HYBRIDCAT_BUILD_PYTHON "Build the Python module (pybind11)" ${_hybridcat_python_default})
if(HYBRIDCAT_BUILD_PYTHON)
  # The static module libraries are linked into the extension, a shared object.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(HybridcatWarnings)
include(HybridcatSanitizers)
include(HybridcatModules)
include(GNUInstallDirs)

configure_file(cmake/version.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/hybridcat/version.h" @ONLY)

add_subdirectory(src)

if(HYBRIDCAT_BUILD_TOOLS)
  add_subdirectory(tools/hybridcat)
endif()

if(HYBRIDCAT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(HYBRIDCAT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(HYBRIDCAT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(HYBRIDCAT_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(HYBRIDCAT_FUZZ)
  add_subdirectory(fuzz)
endif()

include(HybridcatInstall)
