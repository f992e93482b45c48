pmesh_add_integration_test(stereo_depth_service_test
  SOURCES stereo_depth_service_test.cc
  LIBS pmesh_stereo pmesh_runtime)
# The service under test must be built first.
add_dependencies(stereo_depth_service_test stereo-depth)
pmesh_add_integration_test(stereo_camera_test
  SOURCES stereo_camera_test.cc
  LIBS pmesh_stereo pmesh_runtime)
add_dependencies(stereo_camera_test stereo-camera stereo-depth)
# The publisher in-process with a fake camera that disconnects mid-stream.
pmesh_add_integration_test(stereo_camera_reconnect_test
  SOURCES stereo_camera_reconnect_test.cc
  LIBS pmesh_stereo_service pmesh_runtime)
