#include "dashboard/widgets/topic_health_table.h"

#include "dashboard/internal/format.h"

namespace pmesh::dashboard {

std::string TopicHealthTable::title() const {
  return "Topic health";
}

int TopicHealthTable::preferred_rows(const RobotView&, int) const {
  return 2 + static_cast<int>(kTopicCount);
}

void TopicHealthTable::draw(Canvas& canvas, const RobotView& view) const {
  internal::draw_header(canvas, title());
  canvas.put(1, 0, "topic             Hz   age lost  dl  w", Attr::Dim);
  int row = 2;
  for (const TopicHealthRow& h : view.health) {
    const std::string name = topic_name(h.topic);
    canvas.put(row, 0, name, h.seen ? Attr::Normal : Attr::Dim);
    if (!h.seen) {
      canvas.put(row, 15, "     -     -    -   -", Attr::Dim);
    } else {
      const double limit = h.topic == MeshTopic::ServiceStatus ? kServiceGoneAfterS : kStaleAfterS;
      canvas.put(row, 15, internal::format("%5.1f", h.rate_hz), Attr::Normal);
      canvas.put(row, 20, internal::format("%5.1fs", h.age_s),
                 h.age_s > limit ? Attr::Warn : Attr::Normal);
      canvas.put(row, 26, internal::format("%5llu", static_cast<unsigned long long>(h.lost)),
                 h.lost > 0 ? Attr::Warn : Attr::Normal);
    }
    canvas.put(row, 31,
               internal::format("%4llu", static_cast<unsigned long long>(h.deadline_missed)),
               h.deadline_missed > 0 ? Attr::Notice : Attr::Normal);
    canvas.put(row, 35, internal::format("%3u", h.writers),
               h.writers == 0 ? Attr::Dim : Attr::Normal);
    ++row;
  }
}

}  // namespace pmesh::dashboard
