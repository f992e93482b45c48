# Test registration. Every test executable is one CTest test.
#
# Integration tests talk over real DDS; each gets a DDS domain id of its own (in the environment
# as PMESH_TEST_DOMAIN) so that `ctest -j2` can run them side by side without crosstalk.
# Domain ids 0..9 are left to people running the demo by hand. Two build trees running their
# suites at the same time on one machine set different bases (-DPMESH_TEST_DOMAIN_BASE=...).
set(PMESH_TEST_DOMAIN_BASE 10 CACHE STRING "DDS domain id of the first test executable")
set_property(GLOBAL PROPERTY PMESH_NEXT_TEST_DOMAIN ${PMESH_TEST_DOMAIN_BASE})

# The tests' own headers (fixtures, helpers shared between test folders), staged like a module's
# (cmake/PmeshModules.cmake): every test and benchmark may include "tests/...".
add_library(pmesh_test_headers INTERFACE)
set(_pmesh_test_header_root ${PROJECT_BINARY_DIR}/include/pmesh_test_headers)
file(REMOVE_RECURSE ${_pmesh_test_header_root})
file(GLOB_RECURSE _pmesh_test_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/*.h)
foreach(h ${_pmesh_test_headers})
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${h})
  get_filename_component(dir ${_pmesh_test_header_root}/${rel} DIRECTORY)
  file(MAKE_DIRECTORY ${dir})
  file(CREATE_LINK ${h} ${_pmesh_test_header_root}/${rel} SYMBOLIC)
endforeach()
target_include_directories(pmesh_test_headers INTERFACE ${_pmesh_test_header_root})

function(_pmesh_add_gtest kind name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS;ENVIRONMENT" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} pmesh_test_headers GTest::gtest GTest::gmock
                                        GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE PMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             PMESH_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  add_test(NAME ${name} COMMAND ${name})
  get_property(domain GLOBAL PROPERTY PMESH_NEXT_TEST_DOMAIN)
  math(EXPR next "${domain} + 1")
  if(next GREATER 232)
    message(FATAL_ERROR "out of DDS domain ids for tests")
  endif()
  set_property(GLOBAL PROPERTY PMESH_NEXT_TEST_DOMAIN ${next})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES
    LABELS "${kind};${ARG_LABELS}"
    TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT "PMESH_TEST_DOMAIN=${domain};PMESH_BIN_DIR=${PROJECT_BINARY_DIR}/bin;${ARG_ENVIRONMENT}")
endfunction()

# pmesh_add_unit_test(NAME SOURCES ... LIBS ...): fast, no DDS, no processes.
function(pmesh_add_unit_test name)
  _pmesh_add_gtest(unit ${name} ${ARGN})
endfunction()

# pmesh_add_integration_test(NAME SOURCES ... LIBS ...): real processes over real DDS.
function(pmesh_add_integration_test name)
  _pmesh_add_gtest(integration ${name} ${ARGN})
  target_link_libraries(${name} PRIVATE pmesh_test_support)
endfunction()

# The code's format, checked like a test so that CI refuses what clang-format would change.
find_program(PMESH_CLANG_FORMAT NAMES clang-format clang-format-14)
if(PMESH_CLANG_FORMAT)
  add_test(NAME format_check
           COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${PMESH_CLANG_FORMAT}
                   -DSOURCE_ROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_format.cmake)
  set_tests_properties(format_check PROPERTIES LABELS "unit;format" TIMEOUT 300)
else()
  message(STATUS "clang-format not found: the format_check test is not registered")
endif()

# Adds every immediate subfolder of the current folder that has a CMakeLists.txt, so that a new
# module (or its tests) joins the build without editing a shared list.
function(pmesh_add_present_subdirectories)
  file(GLOB children LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(SORT children)
  foreach(child ${children})
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${child} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${child}/CMakeLists.txt)
      add_subdirectory(${child})
    endif()
  endforeach()
endfunction()
