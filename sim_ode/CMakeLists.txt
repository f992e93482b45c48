# sim_ode: the ODE 3D Pioneer 3-AT simulator.
#   pmesh_sim_core  world, robot model, sonar, truth, trajectory picture: no DDS, no sockets
#   pioneer-sim     the program: the core on a clock, the ARCOS server, SimTruth on DDS
#   arcos_server/   the robot's microcontroller as an ARCOS server (pmesh_arcos_server)
pmesh_add_present_subdirectories()

add_library(pmesh_sim_core
  geometry2d.cc
  ode_library.cc
  odometry.cc
  pioneer3at.cc
  simulation.cc
  sonar_ring.cc
  start_pose_check.cc
  trajectory_plotter.cc
  trajectory_recorder.cc
  truth_monitor.cc
  velocity_controller.cc
  world.cc
  world_loader.cc)
target_include_directories(pmesh_sim_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pmesh_sim_core PUBLIC PkgConfig::ODE pmesh_validation PRIVATE yaml-cpp::yaml-cpp ${OpenCV_LIBS})

# The DDS adapter for the truth: the only part of the simulator that knows about DDS.
add_library(pmesh_sim_truth sim_truth_publisher.cc)
target_link_libraries(pmesh_sim_truth PUBLIC pmesh_sim_core pmesh_runtime)

add_library(pmesh_sim_runner sim_clock.cc sim_runner.cc)
target_link_libraries(pmesh_sim_runner PUBLIC pmesh_sim_core pmesh_arcos_server spdlog::spdlog)

add_executable(pioneer-sim main.cc)
target_compile_definitions(pioneer-sim PRIVATE PMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(pioneer-sim PRIVATE pmesh_sim_runner pmesh_sim_truth pmesh_service CLI11::CLI11)
