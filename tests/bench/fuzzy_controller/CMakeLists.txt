# What the fuzzy controller costs.
#   fuzzy_controller_bench           Google Benchmark: engine inference per step, a whole core step,
#                                    a --plan-route replan, a --turn-clearance check,
#                                    and SonarScan received -> WheelCommand written through DDS
#                                    against a live fuzzy-controller process (p50/p99 counters)
#   fuzzy_controller_bench --smoke   the short run CTest does (label bench)
add_executable(fuzzy_controller_bench fuzzy_controller_bench.cc)
target_link_libraries(fuzzy_controller_bench PRIVATE pmesh_fuzzy_core pmesh_runtime pmesh_test_support
                                                     benchmark::benchmark)
set_target_properties(fuzzy_controller_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
add_dependencies(fuzzy_controller_bench fuzzy-controller)

# A DDS domain of its own, from the same pool as the test executables (cmake/PmeshTesting.cmake).
get_property(fuzzy_bench_domain GLOBAL PROPERTY PMESH_NEXT_TEST_DOMAIN)
math(EXPR fuzzy_bench_next "${fuzzy_bench_domain} + 1")
set_property(GLOBAL PROPERTY PMESH_NEXT_TEST_DOMAIN ${fuzzy_bench_next})
add_test(NAME fuzzy_controller_bench_smoke
         COMMAND fuzzy_controller_bench --smoke --benchmark_min_time=0.01)
set_tests_properties(fuzzy_controller_bench_smoke PROPERTIES LABELS bench TIMEOUT 120
                     ENVIRONMENT "PMESH_TEST_DOMAIN=${fuzzy_bench_domain};PMESH_BIN_DIR=${PROJECT_BINARY_DIR}/bin")
target_compile_definitions(fuzzy_controller_bench PRIVATE
  PMESH_FUZZY_DEFAULT_RULES="${PROJECT_SOURCE_DIR}/services/fuzzy_controller/rules/pioneer_avoid.fll")
