pmesh_add_unit_test(arcos_server_test
  SOURCES sip_builder_test.cc config_builder_test.cc arcos_server_test.cc test_client.cc
  LIBS pmesh_arcos_server pmesh_arcos)
