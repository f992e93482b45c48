# The simulated stereo camera (no DDS): the rig model with its true calibration, the CPU renderer,
# the chessboard renderer, and the worker that renders frames beside the simulation loop.
add_library(pmesh_sim_camera
  chessboard_renderer.cc
  pinhole_camera.cc
  robot_body_pose.cc
  scene_renderer.cc
  sim_camera.cc
  stereo_rig.cc)
target_link_libraries(pmesh_sim_camera PUBLIC pmesh_sim_core pmesh_stereo ${OpenCV_LIBS}
  PRIVATE Threads::Threads)
pmesh_export_headers(pmesh_sim_camera HEADERS pose3.h CORE)
# The renderer's per-pixel loops want full optimisation in every build type; portable flags only
# (-fno-trapping-math lets its selects vectorise: nothing reads floating-point exceptions).
target_compile_options(pmesh_sim_camera PRIVATE -O3 -fno-math-errno -fno-trapping-math)
