# sim_ode: the ODE 3D Pioneer 3-AT simulator.
#   pmesh_sim_core  world, robot model, sonar, truth, trajectory picture: no DDS, no sockets
#   camera/         the stereo camera: rig model, CPU renderer, chessboards (pmesh_sim_camera)
#   pioneer-sim     the program: the core on a clock, the ARCOS server, SimTruth and StereoFrame
#                   on DDS
#   arcos_server/   the robot's microcontroller as an ARCOS server (pmesh_arcos_server)
pmesh_add_present_subdirectories()

add_library(pmesh_sim_core
  bump_rings.cc
  front_distance_truth.cc
  free_space_grid.cc
  geometry2d.cc
  mover_path.cc
  ode_library.cc
  odometry.cc
  rate_gyro.cc
  pioneer3at.cc
  position_controller.cc
  run_metrics.cc
  simulation.cc
  sonar_ring.cc
  start_pose_check.cc
  trajectory_csv.cc
  trajectory_plotter.cc
  trajectory_recorder.cc
  truth_monitor.cc
  velocity_controller.cc
  world.cc
  world_generator.cc
  world_loader.cc
  world_footprint.cc
  world_validity.cc
  route_width.cc
  world_writer.cc)
target_link_libraries(pmesh_sim_core PUBLIC PkgConfig::ODE pmesh_arcos pmesh_validation PRIVATE yaml-cpp::yaml-cpp ${OpenCV_LIBS})
pmesh_export_headers(pmesh_sim_core HEADERS robot_port.h stereo_rig_spec.h world_spec.h CORE)

# The DDS adapter for the truth: the only part of the simulator that knows about DDS.
add_library(pmesh_sim_truth sim_truth_publisher.cc)
target_link_libraries(pmesh_sim_truth PUBLIC pmesh_sim_core pmesh_runtime)
pmesh_export_headers(pmesh_sim_truth)

# The DDS adapter for the camera: rendered pairs out as StereoFrame.
add_library(pmesh_sim_camera_publisher stereo_frame_publisher.cc)
target_link_libraries(pmesh_sim_camera_publisher PUBLIC pmesh_sim_camera pmesh_runtime)
pmesh_export_headers(pmesh_sim_camera_publisher)

add_library(pmesh_sim_runner sim_clock.cc sim_runner.cc)
target_link_libraries(pmesh_sim_runner PUBLIC pmesh_sim_core pmesh_arcos_server spdlog::spdlog)
pmesh_export_headers(pmesh_sim_runner)

add_executable(pioneer-sim main.cc)
target_link_libraries(pioneer-sim PRIVATE pmesh_sim_runner pmesh_sim_truth pmesh_sim_camera
  pmesh_sim_camera_publisher pmesh_stereo pmesh_service CLI11::CLI11)
pmesh_export_headers(pioneer-sim)
pmesh_install_programs(pioneer-sim)

# The avoidance benchmark's judge: a run's metrics from its world file and trajectory CSV.
add_executable(avoid-metrics avoid_metrics_main.cc)
target_link_libraries(avoid-metrics PRIVATE pmesh_sim_core pmesh_validation CLI11::CLI11)
pmesh_export_headers(avoid-metrics)
pmesh_install_programs(avoid-metrics)
