# pioneer-sim's ARCOS server end to end: the real simulator process, driven over TCP by the
# test's own small client (tests/unit/arcos_server/test_client.cc), not by the bridge.
pmesh_add_integration_test(arcos_server_integration_test
  SOURCES arcos_server_integration_test.cc ${PROJECT_SOURCE_DIR}/tests/unit/arcos_server/test_client.cc
  LIBS pmesh_arcos)
target_include_directories(arcos_server_integration_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/arcos_server)
if(TARGET pioneer-sim)
  add_dependencies(arcos_server_integration_test pioneer-sim)
endif()
