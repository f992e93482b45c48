#include "idl/tools/pmesh_topic/tool_support.h"

#include <algorithm>

namespace pmesh::topic_tool {

const json::TopicEntry& require_topic(const std::string& name) {
  if (const auto* entry = json::find_topic(name)) return *entry;
  throw UsageError("unknown topic '" + name + "'; known topics: " + json::topic_names());
}

QosSettings tool_reader_qos(const json::TopicEntry& entry,
                            const std::vector<QosOverride>& overrides) {
  QosSettings qos = entry.default_qos();
  qos.deadline.reset();  // a reader without a deadline matches writers with any deadline
  // Camera frames are big: a short history is enough to keep up with them.
  const int depth = entry.qos_kind == QosKind::CameraFrames ? 4 : 64;
  if (qos.history_depth != 0) qos.history_depth = std::max(qos.history_depth, depth);
  return apply_overrides(qos, entry.name, overrides);
}

}  // namespace pmesh::topic_tool
