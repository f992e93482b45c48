# CTest driver (cmake -P): builds the fuzzers with clang in a build tree of their own and runs each
# for a bounded number of inputs from the seed corpus, under ASan and UBSan. Fails when the build
# fails or a fuzzer finds a crash, a leak, undefined behaviour or a broken invariant.
#   -DPMESH_ROOT=<source tree> -DWORK=<scratch dir> -DCLANGXX=<clang++> -DRUNS=<inputs per fuzzer>
foreach(var PMESH_ROOT WORK CLANGXX RUNS)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_fuzzers.cmake needs -D${var}=...")
  endif()
endforeach()
set(FUZZ ${PMESH_ROOT}/services/arcos/fuzz)

execute_process(
  COMMAND ${CMAKE_COMMAND} -S ${FUZZ}/standalone -B ${WORK}/build -DCMAKE_CXX_COMPILER=${CLANGXX}
          -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPMESH_ROOT=${PMESH_ROOT}
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the fuzzers failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK}/build --parallel 2 RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the fuzzers failed (${rc})")
endif()

foreach(target parser sip)
  # libFuzzer adds what it finds to the first corpus directory: a scratch one, so the seeds in
  # the source tree stay as they are.
  set(found ${WORK}/found_${target})
  file(REMOVE_RECURSE ${found})
  file(MAKE_DIRECTORY ${found})
  execute_process(
    COMMAND ${WORK}/build/arcos_${target}_fuzzer -runs=${RUNS} -max_len=600 -seed=1
            -print_final_stats=1 -artifact_prefix=${WORK}/crash_${target}_ ${found}
            ${FUZZ}/corpus/${target}
    RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "arcos_${target}_fuzzer failed (${rc}); the input is in ${WORK}/crash_${target}_*")
  endif()
  message(STATUS "arcos_${target}_fuzzer: ${RUNS} inputs, no failure")
endforeach()
