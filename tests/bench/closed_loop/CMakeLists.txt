# Latency through the live mesh with stereo: pioneer-sim (camera on, real time) + sip-bridge +
# stereo-depth + fuzzy-controller as real processes; from a StereoFrame's exposure (stamp_ns) to
# the StereoObstacle written and to the WheelCommand written at the first controller step using it.
#   closed_loop_bench                            the measurement (30 simulated seconds)
#   closed_loop_bench --benchmark_filter=/6/     the short mode CTest smoke-runs (label bench)
add_executable(closed_loop_bench closed_loop_latency_bench.cc)
target_link_libraries(closed_loop_bench PRIVATE pmesh_test_support pmesh_runtime benchmark::benchmark)
target_compile_definitions(closed_loop_bench PRIVATE PMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(closed_loop_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
add_dependencies(closed_loop_bench pioneer-sim sip-bridge stereo-depth fuzzy-controller)
add_test(NAME closed_loop_bench_smoke COMMAND closed_loop_bench --benchmark_filter=/6/)
# A DDS domain of its own, from the same pool as the test executables (cmake/PmeshTesting.cmake).
get_property(closed_loop_bench_domain GLOBAL PROPERTY PMESH_NEXT_TEST_DOMAIN)
math(EXPR closed_loop_bench_next "${closed_loop_bench_domain} + 1")
set_property(GLOBAL PROPERTY PMESH_NEXT_TEST_DOMAIN ${closed_loop_bench_next})
set_tests_properties(closed_loop_bench_smoke PROPERTIES LABELS bench TIMEOUT 180
                     ENVIRONMENT "PMESH_TEST_DOMAIN=${closed_loop_bench_domain};PMESH_BIN_DIR=${PROJECT_BINARY_DIR}/bin")
