pmesh_add_unit_test(arcos_codec_test
  SOURCES packet_test.cc command_test.cc sip_test.cc packet_parser_test.cc config_packet_test.cc
  LIBS pmesh_arcos)
