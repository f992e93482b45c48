# pioneer-sim as a MobileSim stand-in, over TCP to the real process: HEAD, DHEAD and MOVE judged
# from the SIP pose, the CONFIG reply read by the tests' own decoder, and a client that wanders
# like ARIA's example past the corridor's first obstacle.
pmesh_add_integration_test(arcos_motion_integration_test
  SOURCES arcos_motion_integration_test.cc ${PROJECT_SOURCE_DIR}/tests/unit/arcos_server/test_client.cc
  LIBS pmesh_arcos)
target_include_directories(arcos_motion_integration_test PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/unit/arcos_server ${PROJECT_SOURCE_DIR}/tests/unit/arcos)
if(TARGET pioneer-sim)
  add_dependencies(arcos_motion_integration_test pioneer-sim)
endif()
