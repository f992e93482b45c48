# sip-bridge, the program, against the simulator's ARCOS server embedded in the test.
pmesh_add_integration_test(sip_bridge_emulator_test
  SOURCES bridge_emulator_test.cc
  LIBS pmesh_arcos_server pmesh_runtime)
add_dependencies(sip_bridge_emulator_test sip-bridge)

# sip-bridge against pioneer-sim, with pmesh-topic publishing the commands.
pmesh_add_integration_test(sip_bridge_sim_test
  SOURCES bridge_sim_test.cc
  LIBS pmesh_runtime)
add_dependencies(sip_bridge_sim_test sip-bridge)
foreach(program pioneer-sim pmesh-topic)
  if(TARGET ${program})
    add_dependencies(sip_bridge_sim_test ${program})
  endif()
endforeach()
