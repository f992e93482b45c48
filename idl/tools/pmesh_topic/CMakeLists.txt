# pmesh-topic: the mesh's topic tool (list, echo, hz, pub). One file per command; the rate
# arithmetic of hz is a library of its own so that unit tests reach it without DDS.
add_library(pmesh_topic_tool STATIC
  echo_command.cc
  hz_command.cc
  list_command.cc
  pub_command.cc
  rate_meter.cc
  tool_support.cc)
target_link_libraries(pmesh_topic_tool PUBLIC pmesh_json pmesh_service CLI11::CLI11)
pmesh_export_headers(pmesh_topic_tool)

add_executable(pmesh-topic main.cc)
target_link_libraries(pmesh-topic PRIVATE pmesh_topic_tool)
pmesh_export_headers(pmesh-topic)
pmesh_install_programs(pmesh-topic)
