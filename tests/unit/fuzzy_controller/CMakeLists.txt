pmesh_add_unit_test(fuzzy_controller_test
  SOURCES fuzzy_engine_test.cc rule_base_behaviour_test.cc input_fusion_test.cc safety_policy_test.cc
          controller_core_test.cc whole_ring_test.cc fll_checks_test.cc too_near_test.cc
          goal_mode_test.cc boundary_follower_test.cc turn_clearance_test.cc route_planning_test.cc
          route_follower_test.cc map_image_test.cc map_matcher_test.cc motion_watch_test.cc
          crossing_guard_test.cc arc_slip_test.cc door_pass_test.cc give_way_test.cc
  LIBS pmesh_fuzzy_core)
# The shipped rule base, from the source tree (tests are never installed).
target_compile_definitions(fuzzy_controller_test PRIVATE
  PMESH_FUZZY_DEFAULT_RULES="${PROJECT_SOURCE_DIR}/services/fuzzy_controller/rules/pioneer_avoid.fll"
  PMESH_FUZZY_GOAL_RULES="${PROJECT_SOURCE_DIR}/services/fuzzy_controller/rules/pioneer_goal.fll")
