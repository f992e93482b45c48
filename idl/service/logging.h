// Logging set-up shared by every program: spdlog to stderr, lines tagged with the program name.
#pragma once

#include <string>

namespace pmesh {

// Sets the default logger's name, pattern and level ("trace" ... "off"); throws
// std::invalid_argument on an unknown level.
void setup_logging(const std::string& program, const std::string& level);

}  // namespace pmesh
