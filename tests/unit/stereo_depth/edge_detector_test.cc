// EdgeDetector must give exactly cv::Canny(gray, edges, low, high, 3, false) and cv::Sobel's
// derivatives (BORDER_REPLICATE) on every pixel, and ContourExtractor, which now uses it, must
// list exactly the contour pixels the old code (cv::Canny + a per-pixel Sobel) listed.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "services/stereo_depth/contour_extractor.h"
#include "services/stereo_depth/edge_detector.h"
#include "tests/unit/stereo_depth/test_data.h"

namespace pmesh::stereo {
namespace {

using Thresholds = std::pair<double, double>;

// Pairs that exercise flooring (non-integers), low == high, swapped arguments, a negative low,
// and thresholds above any L1 magnitude (2040).
const std::vector<Thresholds> kThresholds = {{40, 120},    {60, 180},         {0, 0},    {100, 100},
                                             {10.5, 30.7}, {39.999, 120.001}, {120, 40}, {-5, 3},
                                             {300, 600},   {1500, 3000}};

int differing(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return -1;
  cv::Mat ne;
  cv::compare(a, b, ne, cv::CMP_NE);
  return cv::countNonZero(ne);
}

// Runs `detector` and cv::Canny / cv::Sobel on `gray`; every difference is a failure.
void expect_same_as_opencv(EdgeDetector& detector, const cv::Mat& gray, const std::string& what) {
  cv::Mat edges, dx, dy;
  detector.detect(gray, edges, dx, dy);
  cv::Mat ref_edges, ref_dx, ref_dy;
  cv::Canny(gray, ref_edges, detector.low(), detector.high(), 3, false);
  // Isolated: for a view into a larger image cv::Canny (and the detector) replicate the view's
  // own border rather than read the pixels around it; for whole images this changes nothing.
  const int border = cv::BORDER_REPLICATE | cv::BORDER_ISOLATED;
  cv::Sobel(gray, ref_dx, CV_16S, 1, 0, 3, 1, 0, border);
  cv::Sobel(gray, ref_dy, CV_16S, 0, 1, 3, 1, 0, border);
  const std::string where = what + " " + std::to_string(gray.cols) + "x" +
                            std::to_string(gray.rows) + " thresholds " +
                            std::to_string(detector.low()) + "/" + std::to_string(detector.high());
  ASSERT_EQ(edges.type(), CV_8UC1) << where;
  EXPECT_EQ(differing(edges, ref_edges), 0)
      << where << " (cv::Canny has " << cv::countNonZero(ref_edges) << " edge pixels)";
  EXPECT_EQ(differing(dx, ref_dx), 0) << where;
  EXPECT_EQ(differing(dy, ref_dy), 0) << where;
}

void expect_same_for_all_thresholds(const cv::Mat& gray, const std::string& what) {
  for (const auto& [low, high] : kThresholds) {
    EdgeDetector detector(low, high);
    expect_same_as_opencv(detector, gray, what);
  }
}

cv::Mat aloe_640() {
  const std::string path = testing::data_file("aloeL.jpg");
  if (path.empty()) return {};
  cv::Mat gray = cv::imread(path, cv::IMREAD_GRAYSCALE);
  if (gray.empty()) return {};
  cv::Mat scaled;
  cv::resize(gray, scaled, cv::Size(640, gray.rows * 640 / gray.cols), 0, 0, cv::INTER_AREA);
  return scaled;
}

cv::Mat noise(cv::Size size, std::uint64_t seed) {
  cv::Mat img(size, CV_8UC1);
  cv::RNG rng(seed);
  rng.fill(img, cv::RNG::UNIFORM, 0, 256);
  return img;
}

TEST(EdgeDetector, SameAsCvCannyOnAloe) {
  const cv::Mat aloe = aloe_640();
  if (aloe.empty()) GTEST_SKIP() << "opencv-doc's aloeL.jpg is not installed";
  expect_same_for_all_thresholds(aloe, "Aloe");
  // After the pipeline's morphology (the image the pipeline runs Canny on).
  ContourExtractor extractor(ContourOptions{});
  cv::Mat morphology, edges;
  std::vector<cv::Point> pixels;
  extractor.extract(aloe, morphology, edges, pixels);
  expect_same_for_all_thresholds(morphology, "Aloe morphology");
  cv::Mat ref;
  cv::Canny(morphology, ref, ContourOptions{}.canny_low, ContourOptions{}.canny_high);
  EXPECT_EQ(differing(edges, ref), 0);
  EXPECT_GT(cv::countNonZero(ref), 10000);  // a real test: many edges
}

TEST(EdgeDetector, SameAsCvCannyOnNoiseOfOddSizes) {
  // One detector across all sizes: its buffers must follow the size. Widths that are not
  // multiples of 16 or 8 run the 16-, 8- and 1-pixel loops of the suppression (e.g. 30 = 16 +
  // 8 + 6), and the 1-pixel rules must give the same edges as the vector ones.
  EdgeDetector detector(40, 120);
  for (const cv::Size size : {cv::Size(37, 23), cv::Size(641, 479), cv::Size(1, 1), cv::Size(2, 3),
                              cv::Size(9, 1), cv::Size(1, 9), cv::Size(8, 8), cv::Size(17, 16),
                              cv::Size(30, 20), cv::Size(25, 40), cv::Size(640, 480)}) {
    const cv::Mat raw = noise(size, static_cast<std::uint64_t>(size.area()));
    cv::Mat smooth;  // long, thin ridges: the hysteresis has chains to follow
    cv::GaussianBlur(raw, smooth, cv::Size(5, 5), 1.2, 1.2, cv::BORDER_REFLECT);
    expect_same_as_opencv(detector, raw, "noise");
    expect_same_as_opencv(detector, smooth, "smoothed noise");
  }
  for (const cv::Size size : {cv::Size(37, 23), cv::Size(641, 479)}) {
    const cv::Mat raw = noise(size, 7);
    cv::Mat smooth;
    cv::GaussianBlur(raw, smooth, cv::Size(7, 7), 2.0, 2.0, cv::BORDER_REFLECT);
    expect_same_for_all_thresholds(raw, "noise");
    expect_same_for_all_thresholds(smooth, "smoothed noise");
  }
}

TEST(EdgeDetector, SameAsCvCannyOnAView) {
  // A region of a larger image: rows are not contiguous, and the pixels around it are not used.
  const cv::Mat big = noise(cv::Size(700, 500), 3);
  cv::Mat smooth;
  cv::GaussianBlur(big, smooth, cv::Size(5, 5), 1.5);
  EdgeDetector detector(20, 60);
  expect_same_as_opencv(detector, smooth(cv::Rect(3, 5, 641, 479)), "view");
  expect_same_as_opencv(detector, smooth(cv::Rect(1, 1, 37, 23)), "view");
}

TEST(EdgeDetector, ConstantImagesHaveNoEdges) {
  for (const int value : {0, 1, 128, 255}) {
    const cv::Mat flat(cv::Size(641, 479), CV_8UC1, cv::Scalar(value));
    EdgeDetector detector(0, 0);
    cv::Mat edges, dx, dy;
    detector.detect(flat, edges, dx, dy);
    EXPECT_EQ(cv::countNonZero(edges), 0) << value;
    EXPECT_EQ(cv::countNonZero(dx), 0) << value;
    EXPECT_EQ(cv::countNonZero(dy), 0) << value;
    expect_same_for_all_thresholds(flat, "constant " + std::to_string(value));
  }
}

TEST(EdgeDetector, SameAsCvCannyWhereEdgesTouchTheBorder) {
  std::vector<std::pair<std::string, cv::Mat>> images;
  for (const int at : {0, 1, 2, 7, 8, 9}) {
    cv::Mat v(cv::Size(37, 23), CV_8UC1, cv::Scalar(20));
    v.colRange(at, v.cols).setTo(200);  // a vertical step `at` columns from the left border
    images.emplace_back("vertical step at " + std::to_string(at), v);
    cv::Mat r;
    cv::flip(v, r, 1);  // ... and from the right border
    images.emplace_back("vertical step from the right at " + std::to_string(at), r);
    cv::Mat h(cv::Size(37, 23), CV_8UC1, cv::Scalar(20));
    h.rowRange(at, h.rows).setTo(200);
    images.emplace_back("horizontal step at " + std::to_string(at), h);
    cv::Mat b;
    cv::flip(h, b, 0);
    images.emplace_back("horizontal step from the bottom at " + std::to_string(at), b);
  }
  cv::Mat frame(cv::Size(641, 479), CV_8UC1, cv::Scalar(30));
  cv::rectangle(frame, cv::Rect(0, 0, 641, 479), cv::Scalar(220), 1);  // the outermost ring
  cv::rectangle(frame, cv::Rect(1, 1, 639, 477), cv::Scalar(120), 1);
  images.emplace_back("border rings", frame);
  cv::Mat lines(cv::Size(641, 479), CV_8UC1, cv::Scalar(0));
  cv::line(lines, cv::Point(0, 0), cv::Point(640, 478), cv::Scalar(255), 1);
  cv::line(lines, cv::Point(640, 0), cv::Point(0, 478), cv::Scalar(180), 2);
  cv::circle(lines, cv::Point(0, 240), 100, cv::Scalar(90), 3);
  cv::circle(lines, cv::Point(640, 478), 150, cv::Scalar(60), -1);
  images.emplace_back("lines and discs cut by the border", lines);
  for (const auto& [what, image] : images)
    expect_same_for_all_thresholds(image, what);
}

TEST(EdgeDetector, ThresholdsLikeCvCanny) {
  const EdgeDetector swapped(120, 40);
  EXPECT_EQ(swapped.low(), 40);
  EXPECT_EQ(swapped.high(), 120);
  EXPECT_THROW(EdgeDetector(std::nan(""), 10), std::invalid_argument);
  EXPECT_THROW(EdgeDetector(10, std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_THROW(EdgeDetector(10, 1e12), std::invalid_argument);
  EdgeDetector detector(40, 120);
  cv::Mat edges, dx, dy;
  EXPECT_THROW(detector.detect(cv::Mat(), edges, dx, dy), cv::Exception);
  EXPECT_THROW(detector.detect(cv::Mat(10, 10, CV_16UC1, cv::Scalar(0)), edges, dx, dy),
               cv::Exception);
}

// The contour pixels as ContourExtractor computed them before it had its own edge detector:
// cv::Canny, then a 3x3 Sobel at each edge pixel for the slope rule.
std::vector<cv::Point> old_contour_pixels(const cv::Mat& morphology, const ContourOptions& o) {
  cv::Mat edges;
  cv::Canny(morphology, edges, o.canny_low, o.canny_high);
  std::vector<cv::Point> pixels;
  const int m = std::max(o.margin, 1);
  const double slope = o.max_edge_slope;
  for (int y = m; y < edges.rows - m; ++y) {
    const uchar* row = edges.ptr<uchar>(y);
    const uchar* up = morphology.ptr<uchar>(y - 1);
    const uchar* mid = morphology.ptr<uchar>(y);
    const uchar* down = morphology.ptr<uchar>(y + 1);
    for (int x = m; x < edges.cols - m; ++x) {
      if (!row[x]) continue;
      if (slope > 0) {
        const int gx =
            (up[x + 1] - up[x - 1]) + 2 * (mid[x + 1] - mid[x - 1]) + (down[x + 1] - down[x - 1]);
        const int gy =
            (down[x - 1] - up[x - 1]) + 2 * (down[x] - up[x]) + (down[x + 1] - up[x + 1]);
        if (std::abs(gy) > slope * std::abs(gx)) continue;
      }
      pixels.emplace_back(x, y);
    }
  }
  return pixels;
}

TEST(ContourExtractor, SameContourPixelsAsCvCannyWithAPerPixelSobel) {
  const cv::Mat aloe = aloe_640();
  if (aloe.empty()) GTEST_SKIP() << "opencv-doc's aloeL.jpg is not installed";
  struct Case {
    double slope;
    int margin;
    double low, high;
  };
  for (const Case c : {Case{0, 4, 40, 120}, Case{2, 4, 40, 120}, Case{2, 1, 40, 120},
                       Case{0.5, 7, 60, 180}, Case{2, 3, 10.5, 30.5}}) {
    ContourOptions o;
    o.max_edge_slope = c.slope;
    o.margin = c.margin;
    o.canny_low = c.low;
    o.canny_high = c.high;
    ContourExtractor extractor(o);
    cv::Mat morphology, edges;
    std::vector<cv::Point> pixels;
    // Twice: the second frame reuses every buffer and must give the same list.
    for (int frame = 0; frame < 2; ++frame) {
      extractor.extract(aloe, morphology, edges, pixels);
      const std::vector<cv::Point> expected = old_contour_pixels(morphology, o);
      EXPECT_GT(expected.size(), 1000u);
      EXPECT_EQ(pixels, expected) << "slope " << c.slope << " margin " << c.margin;
    }
  }
  // The slope rule really drops pixels (otherwise the comparison above proves little).
  ContourOptions all, steep;
  steep.max_edge_slope = 2;
  ContourExtractor a(all), s(steep);
  cv::Mat morphology, edges;
  std::vector<cv::Point> pa, ps;
  a.extract(aloe, morphology, edges, pa);
  s.extract(aloe, morphology, edges, ps);
  EXPECT_LT(ps.size(), pa.size());
  EXPECT_GT(ps.size(), pa.size() / 4);
}

}  // namespace
}  // namespace pmesh::stereo
