# The format_check test (cmake -P): every C++ file of the project is formatted as the root
# .clang-format says. Fails listing the files that are not; `clang-format -i FILE` fixes one.
#   -DCLANG_FORMAT=<clang-format> -DSOURCE_ROOT=<source tree>
file(GLOB_RECURSE files ${SOURCE_ROOT}/idl/*.cc ${SOURCE_ROOT}/idl/*.h
     ${SOURCE_ROOT}/services/*.cc ${SOURCE_ROOT}/services/*.h ${SOURCE_ROOT}/sim_ode/*.cc
     ${SOURCE_ROOT}/sim_ode/*.h ${SOURCE_ROOT}/dashboard/*.cc ${SOURCE_ROOT}/dashboard/*.h
     ${SOURCE_ROOT}/tests/*.cc ${SOURCE_ROOT}/tests/*.h ${SOURCE_ROOT}/cmake/*.cc)
set(bad "")
foreach(f ${files})
  execute_process(COMMAND ${CLANG_FORMAT} --style=file --dry-run --Werror ${f}
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    file(RELATIVE_PATH rel ${SOURCE_ROOT} ${f})
    list(APPEND bad ${rel})
  endif()
endforeach()
list(LENGTH files checked)
if(bad)
  list(JOIN bad "\n  " text)
  message(FATAL_ERROR "not formatted as .clang-format says (clang-format -i FILE):\n  ${text}")
endif()
message(STATUS "format: ${checked} files as .clang-format says")
