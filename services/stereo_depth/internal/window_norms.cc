// The baseline build of the window norms (see window_norm_rows.inc).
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

}  // namespace pmesh::stereo::internal
