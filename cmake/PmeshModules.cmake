# The module graph, enforced by the build.
#
# No target sees the source tree as a whole. Each library stages its own headers, as symbolic
# links, under an include root of its own in the build tree,
#
#   <build>/include/<target>/<path from the source root>
#
# and exports that root. A target therefore finds exactly the headers of the libraries it links
# (directly or through their PUBLIC links) and its own; an include of any other module's header
# fails to compile. The include paths in the code stay the familiar "sim_ode/world.h",
# "services/arcos/packet.h". A module's internal/ headers are staged too (its public headers may
# need them for a member's type), and the module_graph test refuses an include of another
# module's internal/ header from anywhere but the tests.
#
#   pmesh_export_headers(TARGET [HEADERS h...] [CORE])
#     Stages the header beside each of TARGET's sources (x.cc -> x.h), every header of the
#     target folder's internal/, and the extra HEADERS (header-only parts). CORE marks a
#     functional core: it must not link Cyclone DDS or the generated topic types (checked at
#     configure time) and must not include them (checked by the module_graph test).

set(PMESH_INCLUDE_ROOT ${PROJECT_BINARY_DIR}/include)
set_property(GLOBAL PROPERTY PMESH_CORE_TARGETS "")

function(_pmesh_stage_header target header_abs)
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${header_abs})
  if(rel MATCHES "^\\.\\./")
    message(FATAL_ERROR "${target}: header ${header_abs} is outside the source tree")
  endif()
  set(root ${PMESH_INCLUDE_ROOT}/${target})
  get_filename_component(dir ${root}/${rel} DIRECTORY)
  file(MAKE_DIRECTORY ${dir})
  file(CREATE_LINK ${header_abs} ${root}/${rel} SYMBOLIC)
endfunction()

function(pmesh_export_headers target)
  cmake_parse_arguments(ARG "CORE" "" "HEADERS" ${ARGN})
  get_target_property(source_dir ${target} SOURCE_DIR)
  get_target_property(sources ${target} SOURCES)
  # A fresh root each configure, so a removed header does not linger as a stale link.
  file(REMOVE_RECURSE ${PMESH_INCLUDE_ROOT}/${target})
  set(headers "")
  if(sources)
    foreach(src ${sources})
      if(src MATCHES "^\\$<")  # generator expressions (object libraries): nothing to stage
        continue()
      endif()
      get_filename_component(abs ${src} ABSOLUTE BASE_DIR ${source_dir})
      string(REGEX REPLACE "\\.(cc|cpp|c)$" ".h" header ${abs})
      if(NOT header STREQUAL abs AND EXISTS ${header})
        list(APPEND headers ${header})
      endif()
    endforeach()
  endif()
  file(GLOB internal_headers ${source_dir}/internal/*.h ${source_dir}/internal/*.inc)
  list(APPEND headers ${internal_headers})
  foreach(h ${ARG_HEADERS})
    get_filename_component(abs ${h} ABSOLUTE BASE_DIR ${source_dir})
    if(NOT EXISTS ${abs})
      message(FATAL_ERROR "${target}: no header ${abs}")
    endif()
    list(APPEND headers ${abs})
  endforeach()
  list(REMOVE_DUPLICATES headers)
  foreach(h ${headers})
    _pmesh_stage_header(${target} ${h})
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${h})
  endforeach()
  file(MAKE_DIRECTORY ${PMESH_INCLUDE_ROOT}/${target})
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(${target} INTERFACE $<BUILD_INTERFACE:${PMESH_INCLUDE_ROOT}/${target}>)
  elseif(type STREQUAL "EXECUTABLE")
    target_include_directories(${target} PRIVATE ${PMESH_INCLUDE_ROOT}/${target})
  else()
    target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PMESH_INCLUDE_ROOT}/${target}>)
  endif()
  set_target_properties(${target} PROPERTIES PMESH_STAGED_HEADERS "${headers}")
  set_property(GLOBAL APPEND PROPERTY PMESH_ALL_STAGED_HEADERS ${headers})
  if(ARG_CORE)
    set_property(GLOBAL APPEND PROPERTY PMESH_CORE_TARGETS ${target})
  endif()
endfunction()

# Everything `target` links, directly or through PUBLIC/INTERFACE links, into `out`.
function(_pmesh_link_closure target out)
  set(seen "")
  set(todo ${target})
  while(todo)
    list(POP_FRONT todo t)
    if(NOT TARGET ${t} OR t IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${t})
    get_target_property(type ${t} TYPE)
    set(links "")
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(direct ${t} LINK_LIBRARIES)
      if(direct)
        list(APPEND links ${direct})
      endif()
    endif()
    get_target_property(iface ${t} INTERFACE_LINK_LIBRARIES)
    if(iface)
      list(APPEND links ${iface})
    endif()
    foreach(l ${links})
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" l "${l}")
      if(TARGET ${l})
        get_target_property(aliased ${l} ALIASED_TARGET)
        if(aliased)
          set(l ${aliased})
        endif()
        list(APPEND todo ${l})
      endif()
    endforeach()
  endwhile()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()

# Called once, after every module was added: every header belongs to a target; no core links DDS;
# writes the list of core sources and headers for the module_graph test, which checks that none
# of them includes DDS.
function(pmesh_check_module_graph)
  # A header no target stages could be included by nobody: say so now, not as a missing include.
  get_property(staged GLOBAL PROPERTY PMESH_ALL_STAGED_HEADERS)
  file(GLOB_RECURSE all_headers ${PROJECT_SOURCE_DIR}/idl/*.h ${PROJECT_SOURCE_DIR}/services/*.h
       ${PROJECT_SOURCE_DIR}/sim_ode/*.h ${PROJECT_SOURCE_DIR}/dashboard/*.h)
  foreach(h ${all_headers})
    if(NOT h MATCHES "/fuzz/" AND NOT h IN_LIST staged)
      file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${h})
      message(FATAL_ERROR "module graph: ${rel} belongs to no library; name it in its library's "
                          "pmesh_export_headers(... HEADERS ...) (cmake/PmeshModules.cmake)")
    endif()
  endforeach()
  get_property(cores GLOBAL PROPERTY PMESH_CORE_TARGETS)
  set(forbidden CycloneDDS::ddsc ddsc pmesh_types pmesh_types_idl pmesh_runtime pmesh_service)
  set(files "")
  foreach(core ${cores})
    _pmesh_link_closure(${core} closure)
    foreach(f ${forbidden})
      if(f IN_LIST closure)
        message(FATAL_ERROR "module graph: the core ${core} links ${f}; cores must build without "
                            "Cyclone DDS (see the README's module graph)")
      endif()
    endforeach()
    get_target_property(source_dir ${core} SOURCE_DIR)
    get_target_property(sources ${core} SOURCES)
    foreach(src ${sources})
      get_filename_component(abs ${src} ABSOLUTE BASE_DIR ${source_dir})
      list(APPEND files "${core}=${abs}")
    endforeach()
    get_target_property(headers ${core} PMESH_STAGED_HEADERS)
    foreach(h ${headers})
      list(APPEND files "${core}=${h}")
    endforeach()
  endforeach()
  list(JOIN files "\n" text)
  file(WRITE ${PROJECT_BINARY_DIR}/module_graph_cores.txt "${text}\n")
  file(GLOB idl_files ${PROJECT_SOURCE_DIR}/idl/types/*.idl)
  set(generated "")
  foreach(idl ${idl_files})
    get_filename_component(stem ${idl} NAME_WE)
    list(APPEND generated ${stem}.h)
  endforeach()
  list(JOIN generated ";" generated_text)
  add_test(NAME module_graph
           COMMAND ${CMAKE_COMMAND} -DLIST=${PROJECT_BINARY_DIR}/module_graph_cores.txt
                   -DGENERATED=${generated_text} -DSOURCE_ROOT=${PROJECT_SOURCE_DIR}
                   -P ${PROJECT_SOURCE_DIR}/cmake/check_module_graph.cmake)
  set_tests_properties(module_graph PROPERTIES LABELS "unit")
  # The enforcement itself: a probe that includes a header of a module it does not link must
  # not compile.
  add_library(pmesh_include_probe STATIC EXCLUDE_FROM_ALL
              ${PROJECT_SOURCE_DIR}/cmake/probes/include_unlinked_module.cc)
  target_link_libraries(pmesh_include_probe PRIVATE pmesh_arcos)
  add_test(NAME module_graph_enforced
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target pmesh_include_probe)
  set_tests_properties(module_graph_enforced PROPERTIES LABELS "unit"
                       PASS_REGULAR_EXPRESSION "sim_ode/world.h: No such file or directory")
endfunction()
