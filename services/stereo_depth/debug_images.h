// Debug images of one processed frame, like the published figures: the rectified pair with
// epipolar lines, the morphology output, the contours, and the matches.
#pragma once

#include <string>

#include "services/stereo_depth/stereo_pipeline.h"

namespace pmesh::stereo {

// Writes <dir>/<prefix>_rectified.png, _morphology.png, _contours.png and _matches.png.
// Throws std::runtime_error when a file cannot be written.
void write_debug_images(const std::string& dir, const std::string& prefix,
                        const StereoResult& result);

}  // namespace pmesh::stereo
