# DDS Security end to end: make-security-set's files, the secured mesh (pioneer-sim, sip-bridge,
# pmesh-topic with several identities), and a capture of the loopback wire.
pmesh_add_integration_test(security_test
  SOURCES make_security_set_test.cc secured_mesh_test.cc wire_encryption_test.cc
          security_set_fixture.cc loopback_capture.cc
  LIBS pmesh_runtime pmesh_json
  TIMEOUT 300)
foreach(program pioneer-sim sip-bridge pmesh-topic)
  if(TARGET ${program})
    add_dependencies(security_test ${program})
  endif()
endforeach()
