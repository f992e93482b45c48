# dashboard/: pioneer-dashboard, the ncurses monitor of the mesh (see README.md).
#
#   pmesh_dashboard_core  the model, the widgets, the layout and the in-memory screen: no DDS (its
#                         own sample types, mesh_samples.h; it links neither pmesh_types nor
#                         Cyclone), unit-tested on its own
#   pmesh_dashboard_dds   the thin DDS adapter feeding the model, with the conversions from the
#                         topic types (mesh_conversion)
#   pioneer-dashboard     the program: ncurses screen, keys, --once

add_library(pmesh_dashboard_core
  canvas.cc
  dashboard.cc
  history.cc
  internal/format.cc
  layout.cc
  mesh_model.cc
  text_screen.cc
  topic_health.cc
  widgets/controller_panel.cc
  widgets/robot_panel.cc
  widgets/services_panel.cc
  widgets/sonar_numbers.cc
  widgets/sonar_ring.cc
  widgets/sparklines.cc
  widgets/stereo_panel.cc
  widgets/topic_health_table.cc
  widgets/wheel_bars.cc)
pmesh_export_headers(pmesh_dashboard_core HEADERS mesh_samples.h robot_view.h screen.h widget.h CORE)

add_library(pmesh_dashboard_dds mesh_adapter.cc mesh_conversion.cc)
target_link_libraries(pmesh_dashboard_dds PUBLIC pmesh_dashboard_core pmesh_runtime pmesh_service)
pmesh_export_headers(pmesh_dashboard_dds)

add_executable(pioneer-dashboard main.cc ncurses_screen.cc)
target_link_libraries(pioneer-dashboard PRIVATE pmesh_dashboard_dds pmesh_service pmesh_curses)
pmesh_export_headers(pioneer-dashboard)
pmesh_install_programs(pioneer-dashboard)
