# dashboard/: pioneer-dashboard, the ncurses monitor of the mesh (see README.md).
#
#   pmesh_dashboard_core  the model, the widgets, the layout and the in-memory screen: no DDS calls,
#                         unit-tested on their own (it links the topic types for their C structs)
#   pmesh_dashboard_dds   the thin DDS adapter feeding the model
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
target_link_libraries(pmesh_dashboard_core PUBLIC pmesh_types)
pmesh_export_headers(pmesh_dashboard_core HEADERS robot_view.h screen.h widget.h)

add_library(pmesh_dashboard_dds mesh_adapter.cc)
target_link_libraries(pmesh_dashboard_dds PUBLIC pmesh_dashboard_core pmesh_runtime)
pmesh_export_headers(pmesh_dashboard_dds)

add_executable(pioneer-dashboard main.cc ncurses_screen.cc)
target_link_libraries(pioneer-dashboard PRIVATE pmesh_dashboard_dds pmesh_service pmesh_curses)
pmesh_export_headers(pioneer-dashboard)
pmesh_install_programs(pioneer-dashboard)
