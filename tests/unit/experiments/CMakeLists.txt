pmesh_add_unit_test(probe_metrics_test
  SOURCES link_stats_test.cc run_metrics_test.cc
  LIBS pmesh_probe_core)
