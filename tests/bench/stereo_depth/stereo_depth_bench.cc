// Per-frame cost of the whole contour stereo pipeline (rectify with real maps, gray, morphology,
// Canny, matching, triangulation, front distance) at 640x480 on one core, for each matcher mode,
// beside OpenCV's StereoBM and StereoSGBM computing disparity on the same rectified pair with
// the same disparity range. The pair is Middlebury's Aloe scaled to 640 px wide and cropped to
// 480 rows (opencv-doc examples); a synthetic box scene is the fallback.
#include <benchmark/benchmark.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "services/stereo_depth/contour_extractor.h"
#include "services/stereo_depth/disparity_accuracy.h"
#include "services/stereo_depth/edge_detector.h"
#include "services/stereo_depth/frame_codec.h"
#include "services/stereo_depth/internal/matcher_kernels.h"
#include "services/stereo_depth/stereo_pipeline.h"
#include "services/stereo_depth/stereo_presets.h"
#include "services/stereo_depth/synthetic_scene.h"

namespace {

using namespace pmesh::stereo;

constexpr int kMaxDisparity = 127;  // the pipeline searches 0..127; BM and SGBM get 128 too

struct Pair {
  cv::Mat left, right;
  StereoCalibration calibration;  // not the identity: the pipeline really remaps
};

const Pair& pair() {
  static const Pair p = [] {
    Pair out;
    const std::string dir = "/usr/share/doc/opencv-doc/examples/data/";
    if (std::filesystem::exists(dir + "aloeL.jpg")) {
      const MiddleburyPair aloe =
          load_middlebury(dir + "aloeL.jpg", dir + "aloeR.jpg", dir + "aloeGT.png", 640);
      const int top = (aloe.left.rows - 480) / 2;
      out.left = aloe.left.rowRange(top, top + 480).clone();
      out.right = aloe.right.rowRange(top, top + 480).clone();
    } else {
      SyntheticScene scene;
      scene.boxes.push_back({-0.3, 0.3, -0.2, 0.4, 1.4, {}});
      const SyntheticPair s = render_scene(scene);
      out.left = s.left;
      out.right = s.right;
    }
    out.calibration = StereoCalibration::rectified({640, 480}, 500, 0.1, 319.5, 239.5);
    // A tiny rectifying rotation, so that the maps are not the identity and remap runs.
    cv::Rodrigues(cv::Vec3d(0, 1e-4, 0), out.calibration.R1);
    out.calibration.R2 = out.calibration.R1.clone();
    return out;
  }();
  return p;
}

enum Mode {
  kPublished,
  kNcc,
  kNccSubpixelLr,
  kBest,
  kBestNoCoarse,
  kBestCanny40,
  kBestCanny60,
  kBestNoUniqueness
};

PipelineOptions options(Mode mode) {
  PipelineOptions o;
  o.matcher.max_disparity = kMaxDisparity;
  if (mode == kBestCanny40 || mode == kBestCanny60) {
    // The best mode with more (Canny 40/120) or fewer (60/180) contour pixels than the default
    // 50/150: the method's cost follows the number of contour pixels.
    o.contours.canny_low = mode == kBestCanny40 ? 40 : 60;
    o.contours.canny_high = mode == kBestCanny40 ? 120 : 180;
    mode = kBest;
  }
  o.matcher.zero_mean = mode != kPublished;
  o.matcher.subpixel = o.matcher.lr_check =
      mode == kNccSubpixelLr || mode == kBest || mode == kBestNoCoarse;
  if (mode == kBest || mode == kBestNoCoarse) o.contours.max_edge_slope = 2.0;
  o.matcher.coarse_to_fine = mode == kBest || mode == kBestNoUniqueness;
  if (mode == kBest || mode == kBestNoCoarse) o.matcher.uniqueness = kBestUniqueness;
  if (mode == kBestNoUniqueness) {
    o.matcher.subpixel = o.matcher.lr_check = true;
    o.contours.max_edge_slope = 2.0;
  }
  return o;
}

void BM_Pipeline(benchmark::State& state) {
  cv::setNumThreads(1);
  const Pair& p = pair();
  StereoPipeline pipeline(p.calibration, options(static_cast<Mode>(state.range(0))));
  StageTimes sum;
  std::size_t contours = 0, matched = 0;
  for (auto _ : state) {
    const StereoResult& r = pipeline.process(p.left, p.right);
    benchmark::DoNotOptimize(r.front.distance_m);
    sum.rectify += r.times.rectify;
    sum.contours += r.times.contours;
    sum.match += r.times.match;
    sum.depth += r.times.depth;
    contours = r.stats.searched;
    matched = r.stats.matched;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["contour_px"] = static_cast<double>(contours);
  state.counters["matched_px"] = static_cast<double>(matched);
  state.counters["rectify_ms"] = 1e3 * sum.rectify / n;
  state.counters["contours_ms"] = 1e3 * sum.contours / n;
  state.counters["match_ms"] = 1e3 * sum.match / n;
  state.counters["depth_ms"] = 1e3 * sum.depth / n;
}
BENCHMARK(BM_Pipeline)
    ->ArgName("mode")
    ->Arg(kPublished)
    ->Arg(kNcc)
    ->Arg(kNccSubpixelLr)
    ->Arg(kBestNoCoarse)
    ->Arg(kBest)
    ->Arg(kBestCanny40)
    ->Arg(kBestCanny60)
    ->Arg(kBestNoUniqueness)
    ->Unit(benchmark::kMillisecond);

void BM_StereoBM(benchmark::State& state) {
  cv::setNumThreads(1);
  const Pair& p = pair();
  auto bm = cv::StereoBM::create(kMaxDisparity + 1, 15);
  cv::Mat disparity;
  for (auto _ : state) {
    bm->compute(p.left, p.right, disparity);
    benchmark::DoNotOptimize(disparity.data);
  }
}
BENCHMARK(BM_StereoBM)->Unit(benchmark::kMillisecond);

void BM_StereoSGBM(benchmark::State& state) {
  cv::setNumThreads(1);
  const Pair& p = pair();
  auto sgbm = cv::StereoSGBM::create(0, kMaxDisparity + 1, 5, 8 * 25, 32 * 25, 1, 0, 10, 100, 2);
  cv::Mat disparity;
  for (auto _ : state) {
    sgbm->compute(p.left, p.right, disparity);
    benchmark::DoNotOptimize(disparity.data);
  }
}
BENCHMARK(BM_StereoSGBM)->Unit(benchmark::kMillisecond);

// The speed goal itself, robust to a shared machine whose speed drifts between benchmarks: every
// iteration times one StereoBM run and one pipeline frame back to back, and `speedup` is the
// ratio of their medians. Arg: the pipeline mode.
void BM_SpeedupOverStereoBM(benchmark::State& state) {
  cv::setNumThreads(1);
  const Pair& p = pair();
  StereoPipeline pipeline(p.calibration, options(static_cast<Mode>(state.range(0))));
  auto bm = cv::StereoBM::create(kMaxDisparity + 1, 15);
  cv::Mat disparity;
  std::vector<double> bm_ms, pipeline_ms;
  using Clock = std::chrono::steady_clock;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    bm->compute(p.left, p.right, disparity);
    const auto t1 = Clock::now();
    benchmark::DoNotOptimize(pipeline.process(p.left, p.right).front.distance_m);
    const auto t2 = Clock::now();
    bm_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    pipeline_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
  }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  state.counters["stereobm_ms"] = median(bm_ms);
  state.counters["pipeline_ms"] = median(pipeline_ms);
  state.counters["speedup"] = median(bm_ms) / median(pipeline_ms);
  state.SetLabel(std::string("kernel ") + std::string(internal::chosen_matcher_kernels().name));
}
BENCHMARK(BM_SpeedupOverStereoBM)
    ->ArgName("mode")
    ->Arg(kBest)
    ->Arg(kBestNoUniqueness)
    ->Arg(kBestCanny40)
    ->Unit(benchmark::kMillisecond);

// The contours stage's edge detector alone, beside cv::Canny on the same image: the left image
// after the pipeline's morphology (default ContourOptions, thresholds 50/150). Same edges.
const cv::Mat& morphology_image() {
  static const cv::Mat m = [] {
    ContourExtractor extractor{ContourOptions{}};
    cv::Mat morphology, edges;
    std::vector<cv::Point> pixels;
    extractor.extract(pair().left, morphology, edges, pixels);
    return morphology;
  }();
  return m;
}

void BM_EdgeDetector(benchmark::State& state) {
  cv::setNumThreads(1);
  const cv::Mat& image = morphology_image();
  EdgeDetector detector(ContourOptions{}.canny_low, ContourOptions{}.canny_high);
  cv::Mat edges, dx, dy;
  for (auto _ : state) {
    detector.detect(image, edges, dx, dy);
    benchmark::DoNotOptimize(edges.data);
  }
  state.counters["edge_px"] = cv::countNonZero(edges);
}
BENCHMARK(BM_EdgeDetector)->Unit(benchmark::kMillisecond);

void BM_CvCanny(benchmark::State& state) {
  cv::setNumThreads(1);
  const cv::Mat& image = morphology_image();
  cv::Mat edges;
  for (auto _ : state) {
    cv::Canny(image, edges, ContourOptions{}.canny_low, ContourOptions{}.canny_high);
    benchmark::DoNotOptimize(edges.data);
  }
  state.counters["edge_px"] = cv::countNonZero(edges);
}
BENCHMARK(BM_CvCanny)->Unit(benchmark::kMillisecond);

// The frame codec at 640x480: the Aloe left image (gray, mono8) and the same image in colour
// (bgr8), encoded and decoded as stereo-camera and stereo-depth do, one image per iteration
// (a pair costs twice). Args: pixel format (0 mono8, 1 bgr8), encoding (0 JPEG, 1 PNG), JPEG
// quality. `bytes` is the size of one encoded image (raw: 307200 mono8, 921600 bgr8).
cv::Mat make_codec_image(int format) {
  const cv::Mat& gray = pair().left;
  if (format == 0) return gray;
  const std::string path = "/usr/share/doc/opencv-doc/examples/data/aloeL.jpg";
  const cv::Mat colour = std::filesystem::exists(path) ? cv::imread(path) : cv::Mat();
  cv::Mat bgr;
  if (colour.empty()) {
    cv::cvtColor(gray, bgr, cv::COLOR_GRAY2BGR);
    return bgr;
  }
  // Scaled and cropped as the gray pair is.
  cv::Mat scaled;
  cv::resize(colour, scaled, {640, colour.rows * 640 / colour.cols}, 0, 0, cv::INTER_AREA);
  const int top = (scaled.rows - 480) / 2;
  return scaled.rowRange(top, top + 480).clone();
}

const cv::Mat& codec_image(int format) {
  static const cv::Mat mono = make_codec_image(0);
  static const cv::Mat bgr = make_codec_image(1);
  return format == 0 ? mono : bgr;
}

FrameCodec codec_for(const benchmark::State& state) {
  const auto encoding = state.range(1) == 0 ? FrameEncoding::kJpeg : FrameEncoding::kPng;
  return FrameCodec(encoding,
                    encoding == FrameEncoding::kJpeg ? static_cast<int>(state.range(2)) : 85);
}

void BM_FrameEncode(benchmark::State& state) {
  cv::setNumThreads(1);
  const cv::Mat& image = codec_image(static_cast<int>(state.range(0)));
  const FrameCodec codec = codec_for(state);
  std::vector<uint8_t> bytes;
  for (auto _ : state) {
    codec.encode(image, bytes);
    benchmark::DoNotOptimize(bytes.data());
  }
  state.counters["bytes"] = static_cast<double>(bytes.size());
  state.counters["raw_bytes"] = static_cast<double>(image.total() * image.elemSize());
}

void BM_FrameDecode(benchmark::State& state) {
  cv::setNumThreads(1);
  const cv::Mat& image = codec_image(static_cast<int>(state.range(0)));
  const FrameCodec codec = codec_for(state);
  std::vector<uint8_t> bytes;
  codec.encode(image, bytes);
  for (auto _ : state) {
    cv::Mat decoded =
        FrameCodec::decode(bytes.data(), bytes.size(), image.cols, image.rows, "left");
    benchmark::DoNotOptimize(decoded.data);
  }
  state.counters["bytes"] = static_cast<double>(bytes.size());
}

// Format x (JPEG 70, 85, 95; PNG level 1, the codec's default).
void codec_args(benchmark::internal::Benchmark* b) {
  b->ArgNames({"bgr", "png", "quality"});
  for (int format : {0, 1}) {
    for (int quality : {70, 85, 95})
      b->Args({format, 0, quality});
    b->Args({format, 1, 0});
  }
  b->Unit(benchmark::kMillisecond);
}
BENCHMARK(BM_FrameEncode)->Apply(codec_args);
BENCHMARK(BM_FrameDecode)->Apply(codec_args);

// What the first result costs: a new pipeline (the rectification maps, the matcher's set-up and,
// with warm-up, one made-up frame through every stage) and its first real frame, the best preset.
// Arg: warm-up on (1, the default) or off (0). Counters, means per iteration: construct_ms,
// first_ms (the first process call), second_ms (the next one, for comparison). The time of an
// iteration is all three. cold_construct_ms / cold_first_ms: the same for the first iteration in
// the process, which also pays OpenCV's one-time lazy set-up (meaningful when this benchmark is
// the first to run: --benchmark_filter=FirstFrame, warm-up on is then the cold one).
void BM_FirstFrame(benchmark::State& state) {
  cv::setNumThreads(1);
  const Pair& p = pair();
  PipelineOptions o = options(kBest);
  o.warm_up = state.range(0) != 0;
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  // The first iteration in the process, kept across the runs Google Benchmark makes.
  static bool cold = true;
  static double cold_construct = -1, cold_first = -1;
  double construct = 0, first = 0, second = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    StereoPipeline pipeline(p.calibration, o);
    const auto t1 = Clock::now();
    benchmark::DoNotOptimize(pipeline.process(p.left, p.right).front.distance_m);
    const auto t2 = Clock::now();
    benchmark::DoNotOptimize(pipeline.process(p.left, p.right).front.distance_m);
    const auto t3 = Clock::now();
    construct += ms(t0, t1);
    first += ms(t1, t2);
    second += ms(t2, t3);
    if (cold) {
      cold = false;
      cold_construct = ms(t0, t1);
      cold_first = ms(t1, t2);
    }
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["construct_ms"] = construct / n;
  state.counters["first_ms"] = first / n;
  state.counters["second_ms"] = second / n;
  if (cold_construct >= 0) {
    state.counters["cold_construct_ms"] = cold_construct;
    state.counters["cold_first_ms"] = cold_first;
  }
}
BENCHMARK(BM_FirstFrame)->ArgName("warm_up")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
