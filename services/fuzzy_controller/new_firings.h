// NewFirings: each sonar reading once. A scan carries every transducer's latest reading, so the
// same reading comes again in the next scans, a little older, until its transducer fires again;
// whatever accumulates readings (the sonar map, the motion watch) must take each one once. A
// reading is new when it fired (the scan's stamp less its age) more than 1 ms after the last one
// taken from its transducer: the slack is for the age's rounding. No DDS.
#pragma once

#include <cstdint>
#include <vector>

#include "services/fuzzy_controller/sensor_snapshot.h"

namespace pmesh::fuzzy {

// When reading r of `sonar` was fired: the scan's stamp less the reading's age.
int64_t fired_at_ns(const SonarRange& r, const SonarSnapshot& sonar);

class NewFirings {
 public:
  // True the first time this reading of `sonar` is offered (and remembers it), false again after.
  bool take(const SonarRange& r, const SonarSnapshot& sonar);
  void clear() { fired_ns_.clear(); }

 private:
  std::vector<int64_t> fired_ns_;  // per transducer: when its last taken reading fired
};

}  // namespace pmesh::fuzzy
