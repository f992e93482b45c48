pmesh_add_unit_test(stereo_depth_test
  SOURCES calibration_test.cc matcher_test.cc front_distance_test.cc pipeline_test.cc accuracy_test.cc
          frame_codec_test.cc edge_detector_test.cc kernels_test.cc
          bilinear_remap_test.cc uniqueness_test.cc calibration_limits_test.cc range_test.cc
          compressed_frame_test.cc camera_lateral_test.cc capture_source_test.cc
  LIBS pmesh_stereo pmesh_stereo_service)
