#include "services/sip_bridge/command_ownership.h"

#include <algorithm>
#include <cstdio>

namespace pmesh::sip_bridge {

bool CommandOwnership::on_command(uint64_t writer) {
  if (owner_ == writer) return false;
  if (owner_) ++changes_;
  owner_ = writer;
  return true;
}

std::optional<std::string> CommandOwnership::on_writers(const std::vector<WriterInfo>& writers) {
  writers_ = writers;
  int top = 0;
  for (const WriterInfo& w : writers)
    top = std::max(top, w.strength);
  std::vector<uint64_t> tied;
  for (const WriterInfo& w : writers)
    if (w.strength == top) tied.push_back(w.handle);
  std::sort(tied.begin(), tied.end());
  if (tied.size() < 2) {
    warned_for_.clear();
    return std::nullopt;
  }
  if (tied == warned_for_) return std::nullopt;
  warned_for_ = tied;
  std::string text = std::to_string(tied.size()) +
                     " WheelCommand writers share the top ownership " + "strength " +
                     std::to_string(top) + ": only one drives, chosen by DDS's tie-break (writers:";
  // Appended piece by piece: GCC 12 warns (-Wrestrict, wrongly) on " " + std::string at -O3.
  for (const uint64_t h : tied) {
    text += ' ';
    text += describe(h);
  }
  return text + ")";
}

std::string CommandOwnership::describe(uint64_t writer) const {
  char handle[32];
  std::snprintf(handle, sizeof handle, "%016llx", static_cast<unsigned long long>(writer));
  for (const WriterInfo& w : writers_) {
    if (w.handle == writer) {
      return "writer " + (w.guid.empty() ? std::string(handle) : w.guid) + " (strength " +
             std::to_string(w.strength) + ")";
    }
  }
  return std::string("writer ") + handle;
}

}  // namespace pmesh::sip_bridge
