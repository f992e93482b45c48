pmesh_add_unit_test(posix_io_test
  SOURCES fd_io_test.cc
  LIBS pmesh_posix)
