#include "services/fuzzy_controller/new_firings.h"

namespace pmesh::fuzzy {

int64_t fired_at_ns(const SonarRange& r, const SonarSnapshot& sonar) {
  return sonar.stamp_ns - static_cast<int64_t>(r.age_s * 1e9);
}

bool NewFirings::take(const SonarRange& r, const SonarSnapshot& sonar) {
  if (r.index < 0 || r.index > 255) return false;
  const auto index = static_cast<size_t>(r.index);
  if (index >= fired_ns_.size()) fired_ns_.resize(index + 1, INT64_MIN);
  const int64_t fired_ns = fired_at_ns(r, sonar);
  if (fired_ns <= fired_ns_[index] + 1'000'000) return false;
  fired_ns_[index] = fired_ns;
  return true;
}

}  // namespace pmesh::fuzzy
