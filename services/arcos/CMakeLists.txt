# pmesh_arcos: the ARCOS codec (framing, checksum, command arguments, SIP, sync reply, stream
# parser). Plain C++, no DDS; shared by the bridge and sim_ode's ARCOS server.
add_library(pmesh_arcos STATIC packet.cc packet_parser.cc command.cc sip.cc config_packet.cc)
# Included as "services/arcos/x.h" (from the project root) or "arcos/x.h".
target_include_directories(pmesh_arcos PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_features(pmesh_arcos PUBLIC cxx_std_20)

pmesh_add_present_subdirectories()
