// The matcher's vector kernels (internal/matcher_kernels.h): every implementation this CPU can run
// gives the reference's integers and the same cosine, argmax and norm bits as the baseline.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "services/stereo_depth/internal/matcher_kernels.h"

namespace pmesh::stereo::internal {
namespace {

constexpr int kPad = 64;

// A random image as pair rows (with the zero padding the matcher gives them) and its norms.
struct PairImage {
  cv::Mat gray, pairs, inv_norm, sums;
  PairImage(int width, int height, int n, uint64_t seed) {
    cv::RNG rng(seed);
    gray.create(height, width, CV_8U);
    rng.fill(gray, cv::RNG::UNIFORM, 0, 256);
    pairs = cv::Mat::zeros(height, width + kPad, CV_32S);
    for (int y = 0; y < height; ++y)
      make_pair_row(gray.ptr<uint8_t>(y), width, pairs.ptr<int32_t>(y));
    inv_norm.create(height, width, CV_32F);
    sums.create(height, width, CV_32S);
    std::vector<int32_t> scratch(4 * width);
    std::vector<float> energy(width);
    NormRequest q;
    q.gray = gray.ptr<uint8_t>();
    q.gray_step = gray.step1();
    q.width = width;
    q.height = height;
    q.window = n;
    q.zero_mean = true;
    q.min_norm2 = 0.25f * n * n;
    q.inv_norm = inv_norm.ptr<float>();
    q.inv_step = inv_norm.step1();
    q.sums = sums.ptr<int32_t>();
    q.sums_step = sums.step1();
    q.scratch = scratch.data();
    q.energy = energy.data();
    norms_baseline(q);
  }
};

CandidateRun run_at(const PairImage& im, int n, int x, int y, int j0, int count) {
  const int h = n / 2;
  CandidateRun run;
  run.window = im.pairs.ptr<int32_t>(y - h) + (x - h);
  run.window_stride = im.pairs.step1();
  run.rows = n;
  run.pairs = (n + 1) / 2;
  run.window_sum = im.sums.at<int32_t>(y, x);
  run.window_inv_norm = im.inv_norm.at<float>(y, x);
  run.base = im.pairs.ptr<int32_t>(y - h) + (j0 - h);
  run.stride = im.pairs.step1();
  run.inv_norms = im.inv_norm.ptr<float>(y) + j0;
  run.sums = im.sums.ptr<int32_t>(y) + j0;
  run.count = count;
  return run;
}

TEST(MatcherKernels, BaselineIsFirstAndEveryKernelIsComplete) {
  const auto& all = matcher_kernels();
  ASSERT_FALSE(all.empty());
  EXPECT_EQ(all.front().name, "baseline");
  for (const MatcherKernels& k : all) {
    EXPECT_NE(k.correlate, nullptr) << k.name;
    EXPECT_NE(k.score, nullptr) << k.name;
    EXPECT_NE(k.best, nullptr) << k.name;
    EXPECT_NE(k.norms, nullptr) << k.name;
    EXPECT_NE(k.pair_row, nullptr) << k.name;
  }
}

TEST(MatcherKernels, EveryKernelGivesTheSamePairRows) {
  for (int width : {1, 2, 7, 8, 9, 31, 640, 641}) {
    cv::Mat row(1, width, CV_8U);
    cv::RNG rng(width);
    rng.fill(row, cv::RNG::UNIFORM, 0, 256);
    for (const MatcherKernels& k : matcher_kernels()) {
      std::vector<int32_t> out(width + 1, -1);
      k.pair_row(row.ptr<uint8_t>(), width, out.data());
      for (int x = 0; x < width; ++x) {
        const int32_t next = x + 1 < width ? row.at<uint8_t>(0, x + 1) : 0;
        ASSERT_EQ(out[x], row.at<uint8_t>(0, x) | (next << 16)) << k.name << " " << x;
      }
      EXPECT_EQ(out[width], -1) << k.name << ": wrote past the row";
    }
  }
}

TEST(MatcherKernels, EveryKernelGivesTheReferenceDotsAndTheSameScores) {
  for (int n : {3, 5, 7, 9, 11, 15}) {
    const PairImage im(300, 40, n, 7 + n);
    const int h = n / 2;
    std::vector<int32_t> want(256), got(256);
    std::vector<float> base_scores(256 + 16), scores(256 + 16);
    for (int count : {1, 3, 7, 8, 9, 16, 17, 31, 33, 64, 65, 100, 128}) {
      const int y = 20, x = 150;
      const int j0 = std::max(h, x - count);
      const CandidateRun run = run_at(im, n, x, y, j0, count);
      correlate_reference(run, want.data());
      matcher_kernels().front().score(run, got.data(), base_scores.data());
      const BestCandidate base_best =
          matcher_kernels().front().best(run, got.data(), scores.data());
      for (const MatcherKernels& k : matcher_kernels()) {
        std::fill(got.begin(), got.end(), -1);
        k.correlate(run, got.data());
        for (int i = 0; i < count; ++i)
          ASSERT_EQ(got[i], want[i]) << k.name << " n " << n << " count " << count << " k " << i;
        k.score(run, got.data(), scores.data());
        for (int i = 0; i < count; ++i)
          ASSERT_EQ(scores[i], base_scores[i]) << k.name << " n " << n << " k " << i;
        const BestCandidate b = k.best(run, got.data(), scores.data());
        EXPECT_EQ(b.k, base_best.k) << k.name;
        EXPECT_EQ(b.score, base_best.score) << k.name;
        EXPECT_EQ(b.before, base_best.before) << k.name;
        EXPECT_EQ(b.after, base_best.after) << k.name;
      }
    }
  }
}

TEST(MatcherKernels, BestIsTheFirstOfEqualMaxima) {
  // A window against a row made of copies of itself: every period gives the same top score.
  cv::Mat gray(20, 200, CV_8U);
  cv::RNG rng(3);
  cv::Mat tile(20, 10, CV_8U);
  rng.fill(tile, cv::RNG::UNIFORM, 0, 256);
  for (int x = 0; x < 200; x += 10)
    tile.copyTo(gray.colRange(x, x + 10));
  PairImage im(200, 20, 5, 1);
  im.gray = gray;
  for (int y = 0; y < 20; ++y)
    make_pair_row(gray.ptr<uint8_t>(y), 200, im.pairs.ptr<int32_t>(y));
  std::vector<int32_t> scratch(800);
  std::vector<float> energy(200);
  NormRequest q{gray.ptr<uint8_t>(),
                gray.step1(),
                200,
                20,
                5,
                true,
                6.25f,
                im.inv_norm.ptr<float>(),
                im.inv_norm.step1(),
                im.sums.ptr<int32_t>(),
                im.sums.step1(),
                scratch.data(),
                energy.data()};
  norms_baseline(q);
  const CandidateRun run = run_at(im, 5, 150, 10, 12, 120);  // candidates 12 .. 131
  std::vector<int32_t> dots(136);
  std::vector<float> scores(136 + 16);
  for (const MatcherKernels& k : matcher_kernels()) {
    const BestCandidate b = k.best(run, dots.data(), scores.data());
    EXPECT_EQ(b.k, 8) << k.name;  // position 20 is the first copy of the window at 150
    EXPECT_NEAR(b.score, 1.0f, 1e-6f) << k.name;
  }
}

TEST(MatcherKernels, EveryKernelGivesTheSameNorms) {
  for (int n : {3, 9, 15}) {
    for (bool zero_mean : {false, true}) {
      cv::Mat gray(37, 101, CV_8U);
      cv::RNG rng(n);
      rng.fill(gray, cv::RNG::UNIFORM, 0, 256);
      gray.rowRange(10, 30).setTo(77);  // flat windows: norm 0 with zero-mean
      cv::Mat want_inv(37, 101, CV_32F), want_sums(37, 101, CV_32S);
      std::vector<int32_t> scratch(4 * 101);
      std::vector<float> energy(101);
      NormRequest q{gray.ptr<uint8_t>(),
                    gray.step1(),
                    101,
                    37,
                    n,
                    zero_mean,
                    zero_mean ? 0.25f * n * n : 1e-3f,
                    want_inv.ptr<float>(),
                    want_inv.step1(),
                    want_sums.ptr<int32_t>(),
                    want_sums.step1(),
                    scratch.data(),
                    energy.data()};
      norms_baseline(q);
      // The baseline against the definition at a few places.
      const int h = n / 2;
      for (cv::Point p : {cv::Point(h, h), cv::Point(50, 18), cv::Point(100 - h, 36 - h)}) {
        double s = 0, ss = 0;
        for (int dy = -h; dy <= h; ++dy) {
          for (int dx = -h; dx <= h; ++dx) {
            const double v = gray.at<uint8_t>(p.y + dy, p.x + dx);
            s += v;
            ss += v * v;
          }
        }
        const double e = zero_mean ? ss - s * s / (n * n) : ss;
        const double want = e >= q.min_norm2 ? 1 / std::sqrt(e) : 0;
        EXPECT_NEAR(want_inv.at<float>(p), want, 1e-6 * want + 1e-12) << n << " " << p;
        EXPECT_EQ(want_sums.at<int32_t>(p), static_cast<int32_t>(s));
      }
      EXPECT_EQ(want_inv.at<float>(0, 50), 0.0f);
      for (const MatcherKernels& k : matcher_kernels()) {
        cv::Mat inv(37, 101, CV_32F, cv::Scalar(-1)), sums(37, 101, CV_32S, cv::Scalar(-1));
        q.inv_norm = inv.ptr<float>();
        q.sums = sums.ptr<int32_t>();
        k.norms(q);
        EXPECT_EQ(cv::norm(inv, want_inv, cv::NORM_INF), 0) << k.name << " n " << n;
        EXPECT_EQ(cv::norm(sums, want_sums, cv::NORM_INF), 0) << k.name << " n " << n;
      }
    }
  }
}

TEST(MatcherKernels, RunnerUpReferenceFollowsTheDefinition) {
  // The peak of k = 3 is 2 .. 4 (the scores fall from it on both sides up to there).
  const float s[] = {0.1f, 0.5f, 0.3f, 0.9f, 0.8f, 0.85f, 0.2f};
  EXPECT_FLOAT_EQ(runner_up_reference(s, 7, 3), 0.85f);
  // A peak that falls all the way to both ends leaves nothing outside it.
  const float falling[] = {0.1f, 0.2f, 0.9f, 0.5f, 0.4f};
  EXPECT_EQ(runner_up_reference(falling, 5, 2), -2.f);
  // Plateaus belong to the peak (the walk goes on while the score does not rise).
  const float plateau[] = {0.7f, 0.3f, 0.3f, 0.9f, 0.2f, 0.2f, 0.6f};
  EXPECT_FLOAT_EQ(runner_up_reference(plateau, 7, 3), 0.7f);
  // The ends: the best's neighbours are always part of its peak.
  const float edge[] = {0.9f, 0.95f, 0.1f, 0.4f};
  EXPECT_FLOAT_EQ(runner_up_reference(edge, 4, 0), 0.4f);
  EXPECT_FLOAT_EQ(runner_up_reference(edge, 4, 3), 0.95f);
  EXPECT_EQ(runner_up_reference(edge, 1, 0), -2.f);
}

// Images whose score rows have every shape the peak walk meets: random texture (narrow peaks),
// heavily blurred texture (peaks wider than a vector), exact copies of a tile (equal maxima a
// period apart) and flat stretches (runs of exact zeros, plateaus).
std::vector<PairImage> runner_up_images(int n) {
  std::vector<PairImage> images;
  images.emplace_back(320, 30, n, 11);
  for (int kind = 1; kind < 4; ++kind) {
    PairImage im(320, 30, n, 20 + kind);
    if (kind == 1) {
      cv::GaussianBlur(im.gray, im.gray, {0, 0}, 6);
      cv::normalize(im.gray, im.gray, 0, 255, cv::NORM_MINMAX);
    } else if (kind == 2) {
      for (int x = 16; x < 320; x += 16)
        im.gray.colRange(0, std::min(16, 320 - x))
            .copyTo(im.gray.colRange(x, x + std::min(16, 320 - x)));
    } else {
      for (int x = 0; x < 320; x += 40)
        im.gray.colRange(x, x + 20).setTo(90);
    }
    for (int y = 0; y < 30; ++y)
      make_pair_row(im.gray.ptr<uint8_t>(y), 320, im.pairs.ptr<int32_t>(y));
    std::vector<int32_t> scratch(4 * 320);
    std::vector<float> energy(320);
    NormRequest q{im.gray.ptr<uint8_t>(),
                  im.gray.step1(),
                  320,
                  30,
                  n,
                  true,
                  0.25f * n * n,
                  im.inv_norm.ptr<float>(),
                  im.inv_norm.step1(),
                  im.sums.ptr<int32_t>(),
                  im.sums.step1(),
                  scratch.data(),
                  energy.data()};
    norms_baseline(q);
    images.push_back(im);
  }
  return images;
}

TEST(MatcherKernels, EveryKernelFindsTheReferenceRunnerUpInTheSameCall) {
  std::vector<int32_t> dots(256);
  std::vector<float> scores(256 + 16);
  int checked = 0, with_runner_up = 0;
  for (int n : {5, 9}) {
    const int h = n / 2;
    for (const PairImage& im : runner_up_images(n)) {
      for (int count : {1, 2, 3, 7, 8, 9, 15, 16, 17, 33, 64, 65, 121}) {
        for (int x = 150; x < 300 - h; x += 7) {
          const int y = 15;
          if (im.inv_norm.at<float>(y, x) == 0) continue;  // flat: the matcher does not search
          const int j0 = std::max(h, x - count);
          CandidateRun run = run_at(im, n, x, y, j0, std::min(count, x - h + 1));
          for (const MatcherKernels& k : matcher_kernels()) {
            run.runner_up = false;
            EXPECT_EQ(k.best(run, dots.data(), scores.data()).runner_up, -2.f) << k.name;
            run.runner_up = true;
            const BestCandidate b = k.best(run, dots.data(), scores.data());
            const float want = runner_up_reference(scores.data(), run.count, b.k);
            ASSERT_EQ(b.runner_up, want)
                << k.name << " n " << n << " count " << run.count << " x " << x;
            ++checked;
            with_runner_up += want > -2;
          }
        }
      }
    }
  }
  EXPECT_GT(with_runner_up, checked / 2);
}

}  // namespace
}  // namespace pmesh::stereo::internal
