pmesh_add_integration_test(closed_loop_test
  SOURCES closed_loop_test.cc
  LIBS pmesh_runtime)
add_dependencies(closed_loop_test pioneer-sim sip-bridge fuzzy-controller)
