pmesh_add_integration_test(sim_ode_process_test
  SOURCES pioneer_sim_test.cc
  LIBS pmesh_runtime pmesh_arcos)
add_dependencies(sim_ode_process_test pioneer-sim)
pmesh_add_integration_test(sim_ode_camera_process_test
  SOURCES pioneer_sim_camera_test.cc
  LIBS pmesh_runtime pmesh_stereo)
add_dependencies(sim_ode_camera_process_test pioneer-sim)
