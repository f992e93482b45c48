# Real-time factor of the simulator: headless, sonar on, corridor world, the robot driving.
#   sim_ode_bench                              the measurement (20 simulated seconds a run)
#   sim_ode_bench --benchmark_filter=/2$       the short mode CTest smoke-runs (label bench)
add_executable(sim_ode_bench realtime_factor_bench.cc)
target_link_libraries(sim_ode_bench PRIVATE pmesh_sim_core pmesh_arcos benchmark::benchmark)
target_compile_definitions(sim_ode_bench PRIVATE PMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(sim_ode_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
add_test(NAME sim_ode_bench_smoke COMMAND sim_ode_bench --benchmark_filter=/2$ --benchmark_min_time=0.01)
set_tests_properties(sim_ode_bench_smoke PROPERTIES LABELS bench TIMEOUT 120)

# Render time of the simulated stereo camera (640x480 pair, corridor world, one core); goal
# >= 100 pairs/s. CTest smoke-runs it briefly.
add_executable(sim_camera_bench camera_render_bench.cc)
target_link_libraries(sim_camera_bench PRIVATE pmesh_sim_camera pmesh_sim_core benchmark::benchmark)
target_compile_definitions(sim_camera_bench PRIVATE PMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(sim_camera_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
add_test(NAME sim_camera_bench_smoke COMMAND sim_camera_bench --benchmark_min_time=0.01)
set_tests_properties(sim_camera_bench_smoke PROPERTIES LABELS bench TIMEOUT 120)
