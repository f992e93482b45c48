// DdsError: the exception the mesh runtime throws when a Cyclone DDS call fails. It names the
// call that failed and Cyclone's own reason, so a log line says what went wrong and where.
#pragma once

#include <dds/dds.h>

#include <stdexcept>
#include <string>
#include <string_view>

namespace pmesh {

class DdsError : public std::runtime_error {
 public:
  DdsError(std::string_view what_failed, dds_return_t code);
  dds_return_t code() const { return code_; }

 private:
  dds_return_t code_;
};

// Returns `result` when it is a valid entity handle or a non-negative return code; throws
// DdsError naming `what` otherwise.
dds_return_t check_dds(dds_return_t result, std::string_view what);

}  // namespace pmesh
