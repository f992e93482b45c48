pmesh_add_integration_test(dashboard_integration_test
  SOURCES once_test.cc tmux_test.cc
  LIBS pmesh_runtime)
add_dependencies(dashboard_integration_test pioneer-dashboard)
