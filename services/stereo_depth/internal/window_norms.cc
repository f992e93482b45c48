#include "services/stereo_depth/internal/window_norms.h"

#include <cstddef>
#include <cstdint>

#include "services/stereo_depth/internal/matcher_kernels.h"

namespace pmesh::stereo::internal {
namespace {
#include "services/stereo_depth/internal/window_norm_rows.inc"
}  // namespace

void norms_baseline(const NormRequest& q) {
  window_norm_rows(q.gray, q.gray_step, q.width, q.height, q.window, q.zero_mean, q.min_norm2,
                   q.inv_norm, q.inv_step, q.sums, q.sums_step, q.scratch, q.energy, q.row_begin,
                   q.row_end < 0 ? q.height : q.row_end);
}

void window_inverse_norms(const cv::Mat& gray, int n, bool zero_mean, float min_norm2,
                          cv::Mat& inv_norm, std::vector<int>& scratch, std::vector<float>& energy,
                          cv::Mat* sums) {
  CV_Assert(gray.type() == CV_8UC1 && n % 2 == 1 && gray.cols >= n && gray.rows >= n);
  const int w = gray.cols, h = gray.rows;
  inv_norm.create(h, w, CV_32F);
  if (sums != nullptr) sums->create(h, w, CV_32S);
  scratch.resize(static_cast<std::size_t>(4 * w));
  energy.resize(static_cast<std::size_t>(w));
  NormRequest q;
  q.gray = gray.ptr<uint8_t>();
  q.gray_step = gray.step1();
  q.width = w;
  q.height = h;
  q.window = n;
  q.zero_mean = zero_mean;
  q.min_norm2 = min_norm2;
  q.inv_norm = inv_norm.ptr<float>();
  q.inv_step = inv_norm.step1();
  q.sums = sums != nullptr ? sums->ptr<int32_t>() : nullptr;
  q.sums_step = sums != nullptr ? sums->step1() : 0;
  q.scratch = scratch.data();
  q.energy = energy.data();
  chosen_matcher_kernels().norms(q);
}

}  // namespace pmesh::stereo::internal
