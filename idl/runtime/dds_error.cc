#include "idl/runtime/dds_error.h"

namespace pmesh {

DdsError::DdsError(std::string_view what_failed, dds_return_t code)
    : std::runtime_error(std::string(what_failed) + ": " + dds_strretcode(code) +
                         (code == DDS_RETCODE_NOT_ALLOWED_BY_SECURITY
                              ? " (this participant's DDS Security permissions do not grant it)"
                              : "")),
      code_(code) {}

dds_return_t check_dds(dds_return_t result, std::string_view what) {
  if (result < 0) throw DdsError(what, result);
  return result;
}

}  // namespace pmesh
