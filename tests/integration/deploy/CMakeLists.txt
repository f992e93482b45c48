# deploy/: the launcher as a service manager, its systemd units, two hosts in network
# namespaces, and the end-to-end fault suite. All drive deploy/pioneer-mesh on the built programs.
add_library(pmesh_deploy_test_support STATIC launcher.cc)
target_link_libraries(pmesh_deploy_test_support PUBLIC pmesh_test_support)
target_compile_definitions(pmesh_deploy_test_support PRIVATE PMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

set(_pmesh_mesh_programs pioneer-sim sip-bridge fuzzy-controller pmesh-topic)

pmesh_add_integration_test(deploy_launcher_test
  SOURCES launcher_test.cc
  LIBS pmesh_deploy_test_support
  TIMEOUT 600)
add_dependencies(deploy_launcher_test ${_pmesh_mesh_programs})

pmesh_add_integration_test(deploy_systemd_test
  SOURCES systemd_units_test.cc
  LIBS pmesh_deploy_test_support
  TIMEOUT 600)

pmesh_add_integration_test(deploy_fault_suite_test
  SOURCES fault_suite_test.cc
  LIBS pmesh_deploy_test_support pmesh_runtime
  TIMEOUT 600)
add_dependencies(deploy_fault_suite_test ${_pmesh_mesh_programs} pioneer-dashboard)

pmesh_add_integration_test(deploy_two_hosts_test
  SOURCES two_hosts_test.cc
  LIBS pmesh_deploy_test_support
  TIMEOUT 600)
add_dependencies(deploy_two_hosts_test ${_pmesh_mesh_programs} pioneer-dashboard)
