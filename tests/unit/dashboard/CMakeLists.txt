pmesh_add_unit_test(dashboard_test
  SOURCES
    text_screen_test.cc
    mesh_model_test.cc
    widgets_test.cc
    layout_test.cc
  LIBS pmesh_dashboard_core)
