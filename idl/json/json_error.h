// JsonError: a JSON text or value that cannot become a sample. The message names the type, the
// field path (e.g. "readings[2].range_m") and what is wrong, or the byte where parsing stopped.
#pragma once

#include <stdexcept>
#include <string>

namespace pmesh::json {

class JsonError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace pmesh::json
