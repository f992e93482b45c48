# deploy/experiments/probe: pmesh-probe, the QoS-loss experiments' measuring program.
#   pmesh_probe_core  RunMetrics, LinkStats, the metrics JSON: no DDS, unit-tested alone
#   pmesh_probe_dds   the thin DDS adapter feeding RunMetrics from the mesh's topics
#   pmesh-probe       the program
add_library(pmesh_probe_core STATIC link_stats.cc run_metrics.cc metrics_json.cc)
pmesh_export_headers(pmesh_probe_core CORE)

add_library(pmesh_probe_dds STATIC probe_adapter.cc)
target_link_libraries(pmesh_probe_dds PUBLIC pmesh_probe_core pmesh_runtime pmesh_service)
pmesh_export_headers(pmesh_probe_dds)

add_executable(pmesh-probe main.cc)
target_link_libraries(pmesh-probe PRIVATE pmesh_probe_dds pmesh_service pmesh_validation CLI11::CLI11)
pmesh_export_headers(pmesh-probe)
pmesh_install_programs(pmesh-probe)
