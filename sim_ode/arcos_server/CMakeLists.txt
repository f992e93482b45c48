# pmesh_arcos_server: the simulated robot's microcontroller as an ARCOS server (TCP and pty),
# on the simulator's clock. No DDS, no ODE: it talks to the robot model through RobotPort.
add_library(pmesh_arcos_server STATIC arcos_server.cc arcos_summary.cc internal/config_builder.cc
                                      internal/sip_builder.cc)
# It implements the core's RobotPort, so it depends on the core (never the other way round).
target_link_libraries(pmesh_arcos_server PUBLIC pmesh_arcos pmesh_sim_core PRIVATE pmesh_posix spdlog::spdlog)
pmesh_export_headers(pmesh_arcos_server CORE)
