pmesh_add_integration_test(mesh_runtime_test
  SOURCES qos_behaviour_test.cc
  LIBS pmesh_runtime)
