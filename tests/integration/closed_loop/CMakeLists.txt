pmesh_add_integration_test(closed_loop_test
  SOURCES closed_loop_test.cc
  LIBS pmesh_runtime)
add_dependencies(closed_loop_test pioneer-sim sip-bridge fuzzy-controller)

pmesh_add_integration_test(closed_loop_stereo_test
  SOURCES closed_loop_stereo_test.cc
  TIMEOUT 400
  LIBS pmesh_runtime)
add_dependencies(closed_loop_stereo_test pioneer-sim sip-bridge stereo-depth fuzzy-controller)
# Real time with the camera rendering and stereo-depth matching: its stereo-share check judges
# whether results arrive within the controller's wall-clock stereo deadline, which a machine
# busy with other tests can starve. It runs alone.
set_tests_properties(closed_loop_stereo_test PROPERTIES RUN_SERIAL TRUE)
