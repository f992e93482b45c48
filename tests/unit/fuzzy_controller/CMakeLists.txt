pmesh_add_unit_test(fuzzy_controller_test
  SOURCES fuzzy_engine_test.cc rule_base_behaviour_test.cc input_fusion_test.cc safety_policy_test.cc
          controller_core_test.cc too_near_test.cc
  LIBS pmesh_fuzzy_core)
