// CommandOwnership: who drives. DDS exclusive ownership lets the bridge's reader deliver the
// WheelCommands of one writer at a time (the strongest live one); this tracks which writer that
// is from the publication handle of each sample, counts the changes of owner, and judges the
// list of matched writers: several at the top strength means the choice between them is DDS's
// tie-break, not anyone's decision, which deserves a warning. No DDS here.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pmesh::sip_bridge {

struct WriterInfo {
  uint64_t handle = 0;
  std::string guid;
  int strength = 0;
};

class CommandOwnership {
 public:
  // A command from `writer` was accepted; true when it is a new owner (also the first one).
  bool on_command(uint64_t writer);

  // The matched writers now; returns a warning when several share the top strength and that
  // was not already said for the same set, else nullopt.
  std::optional<std::string> on_writers(const std::vector<WriterInfo>& writers);

  std::optional<uint64_t> owner() const { return owner_; }
  uint64_t owner_changes() const { return changes_; }  // not counting the first owner

  // "writer 1a2b... (strength 100)" for the log, from the last writer list.
  std::string describe(uint64_t writer) const;

 private:
  std::optional<uint64_t> owner_;
  uint64_t changes_ = 0;
  std::vector<WriterInfo> writers_;
  std::vector<uint64_t> warned_for_;  // the tied handles last warned about
};

}  // namespace pmesh::sip_bridge
