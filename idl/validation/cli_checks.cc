#include "idl/validation/cli_checks.h"

#include <cerrno>
#include <cstdlib>

namespace pmesh::validation {

CLI::Validator checked(const Range& range) {
  const std::string description = "NUMBER within " + range.describe();
  return CLI::Validator(
      [range](std::string& text) -> std::string {
        // strtod, not from_chars: it reads "nan", "inf" and hexadecimal the way CLI11's own
        // conversion does, so nothing it would accept slips past this check unexamined.
        const char* begin = text.c_str();
        char* end = nullptr;
        errno = 0;
        const double value = std::strtod(begin, &end);
        if (end == begin || *end != '\0') {
          return "'" + text.substr(0, 40) + "' is not a number within " + range.describe();
        }
        return range_error(value, range);
      },
      description, "checked");
}

}  // namespace pmesh::validation
