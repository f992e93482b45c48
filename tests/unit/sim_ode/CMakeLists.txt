pmesh_add_unit_test(sim_ode_core_test
  SOURCES world_loader_test.cc world_limits_test.cc geometry2d_test.cc velocity_controller_test.cc
    odometry_test.cc position_controller_test.cc
  LIBS pmesh_sim_core)
pmesh_add_unit_test(sim_ode_simulation_test
  SOURCES simulation_test.cc position_commands_test.cc bump_rings_test.cc rate_gyro_test.cc
  LIBS pmesh_sim_core)
pmesh_add_unit_test(sim_ode_world_generator_test
  SOURCES world_generator_test.cc moving_obstacle_test.cc run_metrics_test.cc
  LIBS pmesh_sim_core)
pmesh_add_unit_test(sim_ode_runner_test
  SOURCES sim_runner_test.cc
  LIBS pmesh_sim_runner)
pmesh_add_unit_test(sim_ode_camera_test
  SOURCES camera_render_test.cc
  LIBS pmesh_sim_camera pmesh_sim_core pmesh_stereo)
pmesh_add_unit_test(sim_ode_camera_calibration_test
  SOURCES camera_calibration_test.cc
  LIBS pmesh_sim_camera pmesh_sim_core pmesh_stereo)
