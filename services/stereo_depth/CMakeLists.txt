# services/stereo_depth: the published stereo obstacle detector.
#   pmesh_stereo      the method as a plain library (no DDS): calibration file, rectifier,
#                     contours, window matcher, triangulation, front distance, pipeline,
#                     synthetic scenes for tests
#   stereo-calibrate  chessboard pairs -> one OpenCV YAML calibration
#   stereo-depth      the DDS service: StereoFrame (or files, or cameras) -> StereoObstacle
#   stereo-accuracy   accuracy figures on Middlebury's Aloe and on synthetic scenes
add_library(pmesh_stereo STATIC
  chessboard_calibrator.cc
  contour_extractor.cc
  debug_images.cc
  disparity_accuracy.cc
  edge_detector.cc
  frame_codec.cc
  front_distance_estimator.cc
  internal/bilinear_remap.cc
  internal/matcher_kernels.cc
  internal/window_norms.cc
  rectifier.cc
  stereo_calibration.cc
  stereo_pipeline.cc
  stereo_presets.cc
  synthetic_scene.cc
  triangulator.cc
  window_matcher.cc)
target_link_libraries(pmesh_stereo PUBLIC ${OpenCV_LIBS} pmesh_validation)
pmesh_export_headers(pmesh_stereo CORE)
# The matcher's inner loop wants full optimisation even in other build types; portable flags only.
# -fno-math-errno lets sqrt vectorise; it changes nothing else (the library never reads errno).
target_compile_options(pmesh_stereo PRIVATE -O3 -fno-math-errno)
# On x86-64 the matcher's kernels and the remap also exist for AVX2, in files compiled for AVX2
# alone and called only when the CPU reports it (internal/matcher_kernels.cc, bilinear_remap.cc),
# so the binaries still run on any x86-64.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  target_sources(pmesh_stereo PRIVATE
    internal/matcher_kernels_avx2.cc internal/bilinear_remap_avx2.cc)
  set_source_files_properties(internal/matcher_kernels_avx2.cc internal/bilinear_remap_avx2.cc
    PROPERTIES COMPILE_OPTIONS -mavx2)
  target_compile_definitions(pmesh_stereo PRIVATE PMESH_STEREO_X86_KERNELS=1)
endif()

add_executable(stereo-calibrate stereo_calibrate_main.cc)
target_link_libraries(stereo-calibrate PRIVATE pmesh_stereo pmesh_validation CLI11::CLI11)
pmesh_export_headers(stereo-calibrate)

add_executable(stereo-accuracy stereo_accuracy_main.cc)
target_link_libraries(stereo-accuracy PRIVATE pmesh_stereo pmesh_validation CLI11::CLI11)
pmesh_export_headers(stereo-accuracy)
pmesh_install_programs(stereo-calibrate stereo-accuracy)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/stereo_depth_main.cc)
  add_library(pmesh_stereo_service STATIC stereo_depth_service.cc frame_source.cc
    capture_source.cc capture_device.cc stereo_camera_publisher.cc)
  target_link_libraries(pmesh_stereo_service PUBLIC pmesh_stereo pmesh_service spdlog::spdlog)
  pmesh_export_headers(pmesh_stereo_service)
  add_executable(stereo-depth stereo_depth_main.cc)
  target_link_libraries(stereo-depth PRIVATE pmesh_stereo_service pmesh_validation CLI11::CLI11)
  pmesh_export_headers(stereo-depth)
  # stereo-camera: a stereo camera (or files) -> StereoFrame, raw or compressed.
  add_executable(stereo-camera stereo_camera_main.cc)
  target_link_libraries(stereo-camera PRIVATE pmesh_stereo_service pmesh_validation CLI11::CLI11)
  pmesh_export_headers(stereo-camera)
  pmesh_install_programs(stereo-depth stereo-camera)
endif()
