#include "services/stereo_depth/stereo_presets.h"

#include <stdexcept>
#include <string>

namespace pmesh::stereo {

void apply_preset(std::string_view mode, PipelineOptions& o) {
  if (mode != "published" && mode != "ncc" && mode != "best")
    throw std::invalid_argument("unknown matcher preset '" + std::string(mode) + "'");
  MatcherOptions& m = o.matcher;
  m.zero_mean = mode != "published";
  const bool best = mode == "best";
  m.subpixel = m.lr_check = m.coarse_to_fine = best;
  m.uniqueness = best ? kBestUniqueness : 0.f;
  o.contours.max_edge_slope = best ? 2.0 : 0.0;
}

}  // namespace pmesh::stereo
