pmesh_add_unit_test(sip_bridge_unit_test
  SOURCES conversions_test.cc session_test.cc bridge_core_test.cc command_gate_test.cc link_test.cc
          command_ownership_test.cc
  LIBS pmesh_sip_bridge_core)
