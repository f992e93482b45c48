# services/sip_bridge: the ARCOS/SIP client between the robot (or simulator) and the mesh.
#   arcos/   the ARCOS codec library (pmesh_arcos), shared with sim_ode's ARCOS server
pmesh_add_present_subdirectories()

# The bridge's functional core: links, session, conversions, command gate. No DDS calls (it uses
# the topic types' plain C structs only).
add_library(pmesh_sip_bridge_core STATIC
  bridge_core.cc
  command_gate.cc
  command_ownership.cc
  internal/fd_io.cc
  odometry.cc
  serial_link.cc
  session.cc
  sonar_tracker.cc
  tcp_link.cc
  vel2.cc)
target_include_directories(pmesh_sip_bridge_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pmesh_sip_bridge_core PUBLIC pmesh_arcos pmesh_types)

# The DDS adapter.
add_library(pmesh_sip_bridge STATIC sip_bridge.cc)
target_link_libraries(pmesh_sip_bridge PUBLIC pmesh_sip_bridge_core pmesh_service)

add_executable(sip-bridge main.cc)
target_link_libraries(sip-bridge PRIVATE pmesh_sip_bridge)
