pmesh_add_integration_test(pmesh_topic_test
  SOURCES pmesh_topic_test.cc
  LIBS pmesh_runtime pmesh_json pmesh_topic_samples)
add_dependencies(pmesh_topic_test pmesh-topic)
