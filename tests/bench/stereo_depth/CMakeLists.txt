# Speed of the contour stereo pipeline at 640x480 on one core, beside StereoBM and StereoSGBM on
# the same rectified pair in the same run.
#   stereo_depth_bench                              the measurement
#   stereo_depth_bench --benchmark_min_time=0.01    the short mode CTest smoke-runs (label bench)
add_executable(stereo_depth_bench stereo_depth_bench.cc)
target_link_libraries(stereo_depth_bench PRIVATE pmesh_stereo benchmark::benchmark)
set_target_properties(stereo_depth_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
add_test(NAME stereo_depth_bench_smoke COMMAND stereo_depth_bench --benchmark_min_time=0.01)
set_tests_properties(stereo_depth_bench_smoke PROPERTIES LABELS bench TIMEOUT 120)
