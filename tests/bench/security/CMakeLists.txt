# What DDS Security costs: SonarScan and StereoFrame round trips, participant start-up and
# discovery, without and with security, in one run.
#   security_cost_bench           the measurement (a summary table at the end)
#   security_cost_bench --smoke   the short run CTest does (label bench)
add_executable(security_cost_bench security_cost_bench.cc)
target_link_libraries(security_cost_bench PRIVATE pmesh_runtime pmesh_service pmesh_test_support
                                                  pmesh_bench_ping_pong benchmark::benchmark)
target_compile_definitions(security_cost_bench PRIVATE PMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(security_cost_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
# Two DDS domains of its own (plain and secured), from the pool of cmake/PmeshTesting.cmake.
get_property(security_bench_domain GLOBAL PROPERTY PMESH_NEXT_TEST_DOMAIN)
math(EXPR security_bench_next "${security_bench_domain} + 2")
set_property(GLOBAL PROPERTY PMESH_NEXT_TEST_DOMAIN ${security_bench_next})
add_test(NAME security_cost_bench_smoke
         COMMAND security_cost_bench --smoke --domain ${security_bench_domain})
set_tests_properties(security_cost_bench_smoke PROPERTIES LABELS bench TIMEOUT 180)
