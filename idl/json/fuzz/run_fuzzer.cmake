# CTest driver (cmake -P): builds the JSON fuzzer with clang in a build tree of its own and runs
# it for a bounded number of inputs from the seed corpus, under ASan and UBSan. Fails when the
# build fails or the fuzzer finds a crash, a leak, undefined behaviour or a broken round trip.
#   -DPMESH_ROOT=<source tree> -DWORK=<scratch dir> -DCLANGXX=<clang++> -DRUNS=<inputs>
foreach(var PMESH_ROOT WORK CLANGXX RUNS)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_fuzzer.cmake needs -D${var}=...")
  endif()
endforeach()
set(FUZZ ${PMESH_ROOT}/idl/json/fuzz)
string(REPLACE "clang++" "clang" CLANGC ${CLANGXX})
execute_process(
  COMMAND ${CMAKE_COMMAND} -S ${FUZZ}/standalone -B ${WORK}/build -DCMAKE_CXX_COMPILER=${CLANGXX}
          -DCMAKE_C_COMPILER=${CLANGC} -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPMESH_ROOT=${PMESH_ROOT}
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the JSON fuzzer failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK}/build --parallel 2 RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the JSON fuzzer failed (${rc})")
endif()
# libFuzzer adds what it finds to the first corpus directory: a scratch one, so the seeds in the
# source tree stay as they are.
set(found ${WORK}/found)
file(REMOVE_RECURSE ${found})
file(MAKE_DIRECTORY ${found})
execute_process(
  COMMAND ${WORK}/build/json_decode_fuzzer -runs=${RUNS} -max_len=4096 -seed=1
          -print_final_stats=1 -artifact_prefix=${WORK}/crash_ ${found} ${FUZZ}/corpus
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "json_decode_fuzzer failed (${rc}); the input is in ${WORK}/crash_*")
endif()
message(STATUS "json_decode_fuzzer: ${RUNS} inputs, no failure")
