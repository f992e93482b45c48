# libFuzzer target for pmesh-topic's JSON decoding (parse_json_text and every topic's decoder).
# When clang++ is on the machine, the CTest `json_fuzz` builds it with clang in a separate tree
# (standalone/) and runs it for a bounded number of inputs under ASan and UBSan, like the ARCOS
# codec's fuzzers (services/arcos/fuzz).
set(PMESH_JSON_FUZZ_RUNS 30000 CACHE STRING "Inputs in the json_fuzz test")
get_filename_component(_pmesh_json_fuzz_root ${CMAKE_CURRENT_SOURCE_DIR}/../../.. REALPATH)
find_program(PMESH_CLANGXX NAMES clang++ clang++-14)
if(PMESH_CLANGXX)
  add_test(NAME json_fuzz
           COMMAND ${CMAKE_COMMAND} -DPMESH_ROOT=${_pmesh_json_fuzz_root}
                   -DWORK=${PROJECT_BINARY_DIR}/json_fuzz -DCLANGXX=${PMESH_CLANGXX}
                   -DRUNS=${PMESH_JSON_FUZZ_RUNS} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  set_tests_properties(json_fuzz PROPERTIES LABELS "fuzz" TIMEOUT 600)
else()
  message(STATUS "clang++ not found: the json_fuzz test is not registered")
endif()
