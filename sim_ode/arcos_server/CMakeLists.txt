# pmesh_arcos_server: the simulated robot's microcontroller as an ARCOS server (TCP and pty),
# on the simulator's clock. No DDS, no ODE: it talks to the robot model through RobotPort.
add_library(pmesh_arcos_server STATIC arcos_server.cc internal/posix_io.cc internal/sip_builder.cc)
target_include_directories(pmesh_arcos_server PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pmesh_arcos_server PUBLIC pmesh_arcos PRIVATE spdlog::spdlog)
