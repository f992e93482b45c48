# Write->read latency of the mesh layer between two processes on loopback, beside ddsperf's.
#   mesh_runtime_bench           the measurement (p50/p99 counters and a summary table)
#   mesh_runtime_bench --smoke   the short run CTest does (label bench)
find_program(PMESH_DDSPERF ddsperf REQUIRED)
# The ping-pong pair (ping_pong.h), shared with the other benchmarks that time round trips.
add_library(pmesh_bench_ping_pong INTERFACE)
target_link_libraries(pmesh_bench_ping_pong INTERFACE pmesh_test_headers)
target_link_libraries(pmesh_bench_ping_pong INTERFACE pmesh_runtime)
add_executable(mesh_runtime_bench mesh_latency_bench.cc ddsperf_run.cc)
target_link_libraries(mesh_runtime_bench PRIVATE pmesh_runtime pmesh_service pmesh_test_support
                                                 pmesh_bench_ping_pong benchmark::benchmark)
target_compile_definitions(mesh_runtime_bench PRIVATE PMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                      PMESH_DDSPERF="${PMESH_DDSPERF}")
set_target_properties(mesh_runtime_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
# Two DDS domains of its own (the mesh's and ddsperf's), from the pool of cmake/PmeshTesting.cmake.
get_property(mesh_bench_domain GLOBAL PROPERTY PMESH_NEXT_TEST_DOMAIN)
math(EXPR mesh_bench_ddsperf_domain "${mesh_bench_domain} + 1")
math(EXPR mesh_bench_next "${mesh_bench_domain} + 2")
set_property(GLOBAL PROPERTY PMESH_NEXT_TEST_DOMAIN ${mesh_bench_next})
add_test(NAME mesh_runtime_bench_smoke
         COMMAND mesh_runtime_bench --smoke --domain ${mesh_bench_domain} --ddsperf-domain ${mesh_bench_ddsperf_domain})
set_tests_properties(mesh_runtime_bench_smoke PROPERTIES LABELS bench TIMEOUT 120)
