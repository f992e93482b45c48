# fuzzy-controller: the fuzzy obstacle-avoidance controller (issue 5).
#   pmesh_fuzzy_core     the DDS-free core: FuzzyEngine, InputFusion, SafetyPolicy, ScanWatchdog,
#                        GoalTracker, BoundaryFollower, SonarMap, plan_route,
#                        RouteGuide, RouteFollower, write_map_image, TurnClearance,
#                        NewFirings, MotionWatch, CrossingGuard, ArcSlipCorrection, DoorPass,
#                        ControllerCore
#   pmesh_fuzzy_service  the thin DDS adapter around the core
#   fuzzy-controller     the program (the service, or --eval without DDS)
add_library(pmesh_fuzzy_core STATIC
  fuzzy_engine.cc
  input_fusion.cc
  safety_policy.cc
  controller_core.cc
  goal_tracker.cc
  boundary_follower.cc
  sonar_map.cc
  route_planner.cc
  route_guide.cc
  door_pass.cc
  give_way.cc
  drive_command.cc
  route_follower.cc
  echo_points.cc
  map_matcher.cc
  map_image.cc
  turn_clearance.cc
  new_firings.cc
  motion_watch.cc
  crossing_guard.cc
  arc_slip.cc
  scan_watchdog.cc
  evaluation_report.cc
  internal/fll_checks.cc
  internal/fll_diagnostics.cc)
target_link_libraries(pmesh_fuzzy_core PUBLIC PkgConfig::FUZZYLITE pmesh_validation)
pmesh_export_headers(pmesh_fuzzy_core HEADERS sensor_snapshot.h robot_frame.h CORE)

add_library(pmesh_fuzzy_service STATIC controller_service.cc)
target_link_libraries(pmesh_fuzzy_service PUBLIC pmesh_fuzzy_core pmesh_service)
pmesh_export_headers(pmesh_fuzzy_service)

add_executable(fuzzy-controller main.cc)
target_link_libraries(fuzzy-controller PRIVATE pmesh_fuzzy_service pmesh_validation)
pmesh_export_headers(fuzzy-controller)
pmesh_install_programs(fuzzy-controller)
