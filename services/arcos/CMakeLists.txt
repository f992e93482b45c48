# pmesh_arcos: the ARCOS codec (framing, checksum, command arguments, SIP, sync reply, stream
# parser). Plain C++, no DDS; shared by the bridge and sim_ode's ARCOS server.
add_library(pmesh_arcos STATIC packet.cc packet_parser.cc command.cc sip.cc config_packet.cc)
pmesh_export_headers(pmesh_arcos HEADERS p3at.h CORE)
target_compile_features(pmesh_arcos PUBLIC cxx_std_20)

pmesh_add_present_subdirectories()
