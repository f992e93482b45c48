// EdgeDetector: Canny's edge detector with a 3x3 Sobel and the L1 gradient magnitude, giving
// exactly the edges of cv::Canny(gray, edges, low, high, 3, false) on every pixel (borders
// included), three to four times faster on one core: the magnitude, the threshold tests and the
// non-maximum suppression run 8 pixels at a time (16 where the CPU has AVX2), hysteresis uses
// one preallocated stack, and every buffer is kept from one frame to the next. It also hands out
// the Sobel derivatives (BORDER_REPLICATE, as Canny computes them), so callers need not compute
// them again.
#pragma once

#include <opencv2/core.hpp>

#include <vector>

namespace pmesh::stereo {

class EdgeDetector {
 public:
  // Thresholds as cv::Canny takes them: swapped when low > high, then floored; a pixel's L1
  // magnitude must be above `low` to be an edge, above `high` to seed one. Both must be finite
  // and under 2^31 (cv::Canny's own limit, where its floor to int overflows).
  EdgeDetector(double low, double high);

  // `gray` is CV_8UC1 and not empty. `edges` receives 0/255 (CV_8U), `dx` and `dy` the Sobel
  // derivatives (CV_16S, same size). A view into a larger image is treated as an image of its
  // own (its border replicated, as cv::Canny does). The output Mats are reused when they fit.
  void detect(const cv::Mat& gray, cv::Mat& edges, cv::Mat& dx, cv::Mat& dy);

  double low() const { return low_threshold_; }
  double high() const { return high_threshold_; }

 private:
  void suppress_row(const short* prev, const short* cur, const short* next, const short* dx,
                    const short* dy, uchar* map_row);
  void track_edges();
  void write_edges(cv::Mat& edges) const;

  double low_threshold_, high_threshold_;
  // The floored thresholds, clamped to [0, 32767]: magnitudes are at most 2040, and a pixel
  // with magnitude 0 never survives the suppression, so the clamp changes no result.
  short low_, high_;
  bool avx2_ = false;  // the CPU has AVX2: the suppression runs 16 pixels at a time

  int rows_ = 0, cols_ = 0;
  std::ptrdiff_t map_step_ = 0;
  std::vector<short> magnitude_;  // 3 ring rows + 1 zero row, padded with zeros on both sides
  std::vector<uchar> map_;        // (rows + 2) x map_step_: 0 candidate, 1 not an edge, 2 edge
  std::vector<uchar*> stack_;     // edge pixels whose neighbours are still to be looked at
  uchar** top_ = nullptr;
};

}  // namespace pmesh::stereo
