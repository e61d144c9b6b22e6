# hybridcat_add_module(<name> [INTERFACE] SOURCES <files...> DEPENDS <modules...>
#                      PUBLIC_LIBS <targets...> PRIVATE_LIBS <targets...>)
#
# One library per module, hybridcat::<name>. A module sees the headers of the modules it
# DEPENDS on (directly or through them) and no others: its include root is a folder of the
# build tree that holds only hybridcat/<name>, a link to include/hybridcat/<name>. So an
# include that runs the wrong way fails to build, and the dependencies declared here are the
# architecture (docs/architecture.md draws them).
function(hybridcat_add_module name)
  cmake_parse_arguments(PARSE_ARGV 1 M "INTERFACE" "" "SOURCES;DEPENDS;PUBLIC_LIBS;PRIVATE_LIBS")
  set(target hybridcat_${name})
  set(root ${PROJECT_BINARY_DIR}/module_include/${name})
  file(MAKE_DIRECTORY ${root}/hybridcat)
  if(NOT EXISTS ${root}/hybridcat/${name})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/include/hybridcat/${name} ${root}/hybridcat/${name}
         SYMBOLIC)
  endif()

  set(deps)
  foreach(dep IN LISTS M_DEPENDS)
    list(APPEND deps hybridcat::${dep})
  endforeach()

  if(M_INTERFACE)
    add_library(${target} INTERFACE)
    set(scope INTERFACE)
  else()
    add_library(${target} STATIC ${M_SOURCES})
    set(scope PUBLIC)
    hybridcat_set_warnings(${target})
    target_link_libraries(${target} PRIVATE ${M_PRIVATE_LIBS})
  endif()
  add_library(hybridcat::${name} ALIAS ${target})
  target_compile_features(${target} ${scope} cxx_std_20)
  target_include_directories(${target} ${scope}
    $<BUILD_INTERFACE:${root}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} ${scope} ${deps} ${M_PUBLIC_LIBS})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})

  set_property(GLOBAL APPEND PROPERTY HYBRIDCAT_MODULES ${name})
  set_property(GLOBAL PROPERTY HYBRIDCAT_MODULE_DEPENDS_${name} ${M_DEPENDS})
endfunction()

# hybridcat_module_closure(<module> <out-var>): the modules <module> may include, itself and
# every module it depends on, directly or not.
function(hybridcat_module_closure name out)
  set(result ${name})
  get_property(direct GLOBAL PROPERTY HYBRIDCAT_MODULE_DEPENDS_${name})
  foreach(dep IN LISTS direct)
    hybridcat_module_closure(${dep} sub)
    list(APPEND result ${sub})
  endforeach()
  list(REMOVE_DUPLICATES result)
  set(${out} ${result} PARENT_SCOPE)
endfunction()
