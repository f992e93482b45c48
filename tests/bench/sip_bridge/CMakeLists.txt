# Latency through sip-bridge: SIP bytes in -> SonarScan out, WheelCommand in -> VEL2 bytes out.
#   sip_bridge_bench                               the measurement (p50_us, p99_us counters)
#   sip_bridge_bench --benchmark_min_time=0.05     the short mode CTest smoke-runs (label bench)
add_executable(sip_bridge_bench sip_bridge_latency_bench.cc)
target_link_libraries(sip_bridge_bench PRIVATE pmesh_sip_bridge benchmark::benchmark)
set_target_properties(sip_bridge_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
add_test(NAME sip_bridge_bench_smoke COMMAND sip_bridge_bench --benchmark_min_time=0.05)
# A DDS domain of its own, from the same pool as the test executables (cmake/PmeshTesting.cmake).
get_property(sip_bridge_bench_domain GLOBAL PROPERTY PMESH_NEXT_TEST_DOMAIN)
math(EXPR sip_bridge_bench_next "${sip_bridge_bench_domain} + 1")
set_property(GLOBAL PROPERTY PMESH_NEXT_TEST_DOMAIN ${sip_bridge_bench_next})
set_tests_properties(sip_bridge_bench_smoke PROPERTIES LABELS bench TIMEOUT 120
                     ENVIRONMENT "PMESH_TEST_DOMAIN=${sip_bridge_bench_domain}")
