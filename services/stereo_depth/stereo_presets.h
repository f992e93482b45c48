// The matcher presets of stereo-depth's --mode, in one place for the service, the accuracy
// program and the benchmark: "published" (exactly the paper: raw cosine, nothing else), "ncc"
// (zero-mean windows) and "best" (NCC + sub-pixel + left-right check + coarse-to-fine + no
// horizontal edges + the uniqueness test).
#pragma once

#include <string_view>

#include "services/stereo_depth/stereo_pipeline.h"

namespace pmesh::stereo {

// The uniqueness margin of the best preset, percent (see MatcherOptions::uniqueness).
inline constexpr float kBestUniqueness = 100.f;

// Sets the preset's matcher and contour options in `o`, leaving everything else as it is.
// Throws std::invalid_argument for an unknown name.
void apply_preset(std::string_view mode, PipelineOptions& o);

}  // namespace pmesh::stereo
