# What the dashboard costs.
#   dashboard_cpu_cost                 CPU of a live pioneer-dashboard (in a pseudo-terminal, default
#                                      4 Hz refresh) against a full publisher set, over 20 s: the
#                                      "under 2% of one core" figure. --seconds N for another length.
#   dashboard_render_bench             Google Benchmark of one frame: model view + layout + widgets
#   CTest smoke runs of both (label bench): a 3 s measurement and a minimal benchmark time.
add_executable(dashboard_cpu_cost dashboard_cpu_cost.cc)
target_link_libraries(dashboard_cpu_cost PRIVATE pmesh_runtime pmesh_test_support CLI11::CLI11 util)
set_target_properties(dashboard_cpu_cost PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
add_dependencies(dashboard_cpu_cost pioneer-dashboard)

add_executable(dashboard_render_bench dashboard_render_bench.cc)
target_link_libraries(dashboard_render_bench PRIVATE pmesh_dashboard_core benchmark::benchmark)
set_target_properties(dashboard_render_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)

# A DDS domain of its own, from the same pool as the test executables (cmake/PmeshTesting.cmake).
get_property(dashboard_bench_domain GLOBAL PROPERTY PMESH_NEXT_TEST_DOMAIN)
math(EXPR dashboard_bench_next "${dashboard_bench_domain} + 1")
set_property(GLOBAL PROPERTY PMESH_NEXT_TEST_DOMAIN ${dashboard_bench_next})
add_test(NAME dashboard_cpu_cost_smoke
         COMMAND dashboard_cpu_cost --seconds 3 --domain ${dashboard_bench_domain})
set_tests_properties(dashboard_cpu_cost_smoke PROPERTIES LABELS bench TIMEOUT 120
                     ENVIRONMENT "PMESH_BIN_DIR=${PROJECT_BINARY_DIR}/bin")
add_test(NAME dashboard_render_bench_smoke COMMAND dashboard_render_bench --benchmark_min_time=0.01)
set_tests_properties(dashboard_render_bench_smoke PROPERTIES LABELS bench TIMEOUT 120)
