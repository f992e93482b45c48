// What an integration test needs to know about where it runs: its own DDS domain (CTest gives
// each test executable a different one, so tests run in parallel without crosstalk), where the
// built programs are, and a participant configured like the services'.
#pragma once

#include <string>

#include "idl/runtime/participant.h"

namespace pmesh::testing {

// PMESH_TEST_DOMAIN from CTest, else 200 (a test binary run by hand).
int test_domain();

// Directory of the built programs (build/bin).
std::string bin_dir();

// Path of a built program, e.g. program("pmesh-topic").
std::string program(const std::string& name);

// A participant on the test's domain with the loopback profile.
ParticipantConfig test_participant_config(const std::string& robot = "test-robot");

// A fresh, empty temporary directory for this test (removed by nobody: it is under /tmp).
std::string temp_dir(const std::string& tag);

}  // namespace pmesh::testing
