cmake_minimum_required(VERSION 3.25)
project(hybridcat VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Online object categories and actions from rewards: a hybrid symbolic/subsymbolic learner")

option(HYBRIDCAT_BUILD_TESTS "Build the GoogleTest suites" ON)
option(HYBRIDCAT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(HYBRIDCAT_BUILD_TOOLS "Build the hybridcat command-line tool" ON)
option(HYBRIDCAT_BUILD_EXAMPLES "Build the example programs" ON)
option(HYBRIDCAT_WERROR "Treat compiler warnings as errors" OFF)
option(HYBRIDCAT_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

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

include(HybridcatInstall)
