// The shipped rule base's behaviour at the corners of the input space and its symmetry.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "services/fuzzy_controller/fuzzy_engine.h"

namespace pmesh::fuzzy {
namespace {

constexpr double kCruise = 0.35;

class RuleBase : public ::testing::Test {
 protected:
  EngineResult eval(double left, double right, double front) {
    return engine_.evaluate({left, right, front});
  }
  // Did one of the front-near, equal-sides rules (the documented tie-break) fire?
  static bool tie_break_fired(const EngineResult& r) {
    for (const auto& rule : r.rules) {
      if (!(rule.degree > 0) || rule.rule.find("if front is near") != 0) continue;
      for (const char* term : {"near", "medium", "far"}) {
        const std::string l = std::string("left_front is ") + term + " and";
        const std::string rr = std::string("right_front is ") + term + " then";
        if (rule.rule.find(l) != std::string::npos && rule.rule.find(rr) != std::string::npos)
          return true;
      }
    }
    return false;
  }
  FuzzyEngine engine_ = FuzzyEngine::from_file(PMESH_FUZZY_DEFAULT_RULES);
};

TEST_F(RuleBase, ClearCruisesStraightAtCruiseSpeed) {
  for (double d : {2.0, 2.5, 3.0, 4.5}) {  // 4.5: beyond the universe, clamped
    const EngineResult r = eval(d, d, d);
    EXPECT_NEAR(r.left_mps, kCruise, 0.001) << d;
    EXPECT_NEAR(r.right_mps, kCruise, 0.001) << d;
    EXPECT_NEAR(r.left_mps, r.right_mps, 0.001) << d;
  }
}

TEST_F(RuleBase, CentredInACorridorDrivesStraight) {
  // Side walls about 0.86 m away on both sides, nothing ahead.
  const EngineResult r = eval(0.86, 0.86, 3.0);
  EXPECT_NEAR(r.left_mps, r.right_mps, 0.001);
  EXPECT_GT(r.left_mps, 0.3);
}

TEST_F(RuleBase, ObstacleNearOnTheLeftTurnsRight) {
  for (double front : {3.0, 1.2, 0.7}) {
    const EngineResult r = eval(0.3, 3.0, front);
    EXPECT_GT(r.left_mps, r.right_mps + 0.05) << "front " << front;
  }
  // With the front clear it keeps going forward while it turns.
  const EngineResult r = eval(0.3, 3.0, 3.0);
  EXPECT_GT(r.left_mps + r.right_mps, 0.2);
}

TEST_F(RuleBase, ObstacleNearOnTheRightTurnsLeft) {
  for (double front : {3.0, 1.2, 0.7}) {
    const EngineResult r = eval(3.0, 0.3, front);
    EXPECT_GT(r.right_mps, r.left_mps + 0.05) << "front " << front;
  }
}

TEST_F(RuleBase, FrontBlockedTurnsInPlace) {
  struct Case {
    double left, right;
    int direction;  // +1 left, -1 right
  };
  for (const Case c :
       {Case{3.0, 3.0, +1}, Case{0.3, 3.0, -1}, Case{3.0, 0.3, +1}, Case{0.2, 0.2, +1}}) {
    const EngineResult r = eval(c.left, c.right, 0.2);
    EXPECT_LT(r.left_mps * r.right_mps, 0) << c.left << " " << c.right;  // wheels opposite
    EXPECT_LT(std::abs(r.left_mps + r.right_mps), 0.02) << c.left << " " << c.right;
    EXPECT_GT(c.direction * (r.right_mps - r.left_mps), 0.3) << c.left << " " << c.right;
  }
}

TEST_F(RuleBase, SlowsDownAsTheFrontObstacleApproaches) {
  double previous = 1.0;
  for (double front = 3.0; front >= 0.95; front -= 0.05) {
    const EngineResult r = eval(3.0, 3.0, front);
    const double forward = (r.left_mps + r.right_mps) / 2;
    EXPECT_LE(forward, previous + 1e-4) << front;  // centroid sampling noise
    previous = forward;
  }
  EXPECT_LT(previous, 0.25);
}

TEST_F(RuleBase, MirroredInputsGiveMirroredOutputs) {
  const std::vector<double> grid{0.0, 0.15, 0.35, 0.5, 0.7, 0.9, 1.1, 1.3, 1.6, 2.0, 3.0};
  int compared = 0;
  for (double front : grid) {
    for (double left : grid) {
      for (double right : grid) {
        const EngineResult a = eval(left, right, front);
        const EngineResult b = eval(right, left, front);
        if (tie_break_fired(a) || tie_break_fired(b)) continue;  // documented exception
        EXPECT_NEAR(a.left_mps, b.right_mps, 1e-9) << left << " " << right << " " << front;
        EXPECT_NEAR(a.right_mps, b.left_mps, 1e-9) << left << " " << right << " " << front;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 900);  // most of the 1331 points are not tie-break cases
}

TEST_F(RuleBase, EqualSidesWithTheFrontBlockedAlwaysTurnLeft) {
  // Where the side terms blend, mirrored rules cancel and only the tie-break's margin is left
  // (ControllerCore's turn hold makes that decisive); it is never a right turn.
  for (double side : {0.1, 0.4, 0.75, 1.0, 1.5, 3.0}) {
    for (double front : {0.0, 0.2, 0.4}) {
      const EngineResult r = eval(side, side, front);
      EXPECT_GT(r.right_mps - r.left_mps, 0.01) << side << " " << front;
    }
  }
  const EngineResult pure = eval(3.0, 3.0, 0.2);
  EXPECT_GT(pure.right_mps - pure.left_mps, 0.3);
}

TEST_F(RuleBase, OutputsStayWithinTheWheelRange) {
  for (double f = 0; f <= 3.0; f += 0.25) {
    for (double l = 0; l <= 3.0; l += 0.25) {
      for (double r = 0; r <= 3.0; r += 0.25) {
        const EngineResult out = eval(l, r, f);
        EXPECT_TRUE(std::isfinite(out.left_mps) && std::isfinite(out.right_mps));
        EXPECT_GE(out.left_mps, -0.3);
        EXPECT_LE(out.left_mps, 0.45);
        EXPECT_GE(out.right_mps, -0.3);
        EXPECT_LE(out.right_mps, 0.45);
      }
    }
  }
}

}  // namespace
}  // namespace pmesh::fuzzy
