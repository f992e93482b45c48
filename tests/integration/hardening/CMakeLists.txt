# Hardening (issue 19): every program's numeric flags walked from its --help and given NaN,
# infinities, negative, zero and huge values; bad files and JSON given to the programs; command
# arbitration by DDS exclusive ownership.
pmesh_add_integration_test(hardening_flags_test
  SOURCES numeric_flags_test.cc bad_input_test.cc
  LIBS pmesh_validation
  TIMEOUT 600)
add_dependencies(hardening_flags_test pioneer-sim sip-bridge fuzzy-controller pioneer-dashboard
                 pmesh-topic pmesh-probe)
if(TARGET stereo-depth)
  add_dependencies(hardening_flags_test stereo-depth stereo-calibrate stereo-accuracy)
endif()

pmesh_add_integration_test(command_ownership_test
  SOURCES command_ownership_test.cc
  LIBS pmesh_runtime
  TIMEOUT 120)
add_dependencies(command_ownership_test pmesh-topic)
