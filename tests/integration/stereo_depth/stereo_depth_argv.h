// The stereo-depth command line the stereo integration tests run: this test's domain, a robot
// name, a calibration file, and the mount of the synthetic scenes' camera (0.4 m above the
// floor, 0.1 m ahead of the robot's centre).
#pragma once

#include <string>
#include <vector>

#include "tests/support/test_environment.h"

namespace pmesh::testing {

inline std::vector<std::string> stereo_depth_argv(const std::string& robot,
                                                  const std::string& calibration) {
  return {program("stereo-depth"),
          "--domain",
          std::to_string(test_domain()),
          "--robot",
          robot,
          "--calibration",
          calibration,
          "--camera-height",
          "0.4",
          "--camera-forward",
          "0.1"};
}

}  // namespace pmesh::testing
