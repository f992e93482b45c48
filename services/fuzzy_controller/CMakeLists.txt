# fuzzy-controller: the fuzzy obstacle-avoidance controller (issue 5).
#   pmesh_fuzzy_core     the DDS-free core: FuzzyEngine, InputFusion, SafetyPolicy, ControllerCore
#   pmesh_fuzzy_service  the thin DDS adapter around the core
#   fuzzy-controller     the program (the service, or --eval without DDS)
add_library(pmesh_fuzzy_core STATIC
  fuzzy_engine.cc
  input_fusion.cc
  safety_policy.cc
  controller_core.cc
  evaluation_report.cc
  internal/fll_checks.cc
  internal/fll_diagnostics.cc)
target_include_directories(pmesh_fuzzy_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pmesh_fuzzy_core PUBLIC PkgConfig::FUZZYLITE pmesh_validation)
# The rule base the program loads unless --rules says otherwise.
target_compile_definitions(pmesh_fuzzy_core PUBLIC
  PMESH_FUZZY_DEFAULT_RULES="${CMAKE_CURRENT_SOURCE_DIR}/rules/pioneer_avoid.fll")

add_library(pmesh_fuzzy_service STATIC controller_service.cc)
target_link_libraries(pmesh_fuzzy_service PUBLIC pmesh_fuzzy_core pmesh_service)

add_executable(fuzzy-controller main.cc)
target_link_libraries(fuzzy-controller PRIVATE pmesh_fuzzy_service pmesh_validation)
