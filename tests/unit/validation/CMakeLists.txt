pmesh_add_unit_test(validation_test
  SOURCES checked_number_test.cc bounded_file_test.cc
  LIBS pmesh_validation)
