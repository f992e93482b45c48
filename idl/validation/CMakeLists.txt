# pmesh_validation: the one place the mesh checks numbers and bounds file reads. No DDS: cores
# (the world loader, the fuzzy engine, the stereo calibration) use it as well as the mains.
add_library(pmesh_validation STATIC bounded_file.cc checked_number.cc cli_checks.cc)
pmesh_export_headers(pmesh_validation CORE)
target_link_libraries(pmesh_validation PUBLIC CLI11::CLI11)
