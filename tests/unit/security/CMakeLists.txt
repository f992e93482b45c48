pmesh_add_unit_test(security_set_test
  SOURCES security_set_test.cc
  LIBS pmesh_security)
