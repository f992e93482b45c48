// Inverse norms of the N x N window around every pixel of an 8-bit image, in one pass: running
// integer column sums of I and I^2 (exact), a sliding sum along the row, then 1 / sqrt of the
// (zero-mean) energy in loops the compiler vectorises (for AVX2 too, when the CPU has it: see
// internal/matcher_kernels.h). Pixels whose window does not fit, or whose energy is under
// `min_norm2` (flat windows), get 0.
#pragma once

#include <opencv2/core.hpp>

#include <vector>

namespace pmesh::stereo::internal {

// `sums`, when given, receives each window's sum of intensities as CV_32S (0 where the window
// does not fit): exact, so the zero-mean correlation can be formed in integers.
void window_inverse_norms(const cv::Mat& gray, int n, bool zero_mean, float min_norm2,
                          cv::Mat& inv_norm, std::vector<int>& scratch,
                          std::vector<float>& row_scratch, cv::Mat* sums = nullptr);

}  // namespace pmesh::stereo::internal
