// FuzzyEngine: the fuzzylite Mamdani engine of the controller, loaded from an FLL rule base,
// that turns three distances (left front, right front, front; metres) into two wheel speeds
// (m/s) and tells how strongly each rule fired; a goal-seeking rule base has a fourth input, the
// bearing to the goal. It knows nothing about sensors or DDS.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace fl {
class Engine;
class InputVariable;
class OutputVariable;
class RuleBlock;
}  // namespace fl

namespace pmesh::fuzzy {

// A rule base that cannot be used: the message names the file and, when known, the line.
class RuleBaseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct EngineInputs {
  double left_front_m = 0;
  double right_front_m = 0;
  double front_m = 0;
  // Only for a rule base with the goal_bearing input (the goal-seeking one): where the goal lies,
  // radians from the robot's heading, counter-clockwise (left) positive, in [-pi, pi].
  double goal_bearing_rad = 0;
};

struct RuleFiring {
  std::string rule;   // the rule as written in the FLL file
  double degree = 0;  // activation degree, 0..1
};

struct EngineResult {
  double left_mps = 0;
  double right_mps = 0;
  std::vector<RuleFiring> rules;  // every rule, in file order
};

class FuzzyEngine {
 public:
  // Names the rule base must use for its variables.
  static constexpr const char* kLeftFront = "left_front";
  static constexpr const char* kRightFront = "right_front";
  static constexpr const char* kFront = "front";
  static constexpr const char* kLeftWheel = "left_wheel";
  static constexpr const char* kRightWheel = "right_wheel";
  // The optional fourth input of a goal-seeking rule base (rules/pioneer_goal.fll).
  static constexpr const char* kGoalBearing = "goal_bearing";

  // Loads an FLL file; throws RuleBaseError naming the file (and line) on any problem.
  static FuzzyEngine from_file(const std::string& path);
  // Loads FLL text; `origin` names it in errors.
  static FuzzyEngine from_text(const std::string& fll, const std::string& origin);

  FuzzyEngine(FuzzyEngine&&) noexcept;
  FuzzyEngine& operator=(FuzzyEngine&&) noexcept;
  ~FuzzyEngine();

  // fuzzylite's own readiness check passed and the five variables exist.
  bool ready() const;
  const std::string& origin() const { return origin_; }
  std::string name() const;
  // The universe of an input, e.g. 0..3 m; inputs are clamped to it.
  double input_min() const;
  double input_max() const;
  std::size_t rule_count() const;
  // The rule base has the goal_bearing input: it seeks a goal (ControllerConfig::goal).
  bool seeks_goal() const { return goal_bearing_ != nullptr; }

  // One inference step. Inputs must be finite (the safety policy sees to that).
  EngineResult evaluate(const EngineInputs& inputs);

 private:
  FuzzyEngine(std::unique_ptr<fl::Engine> engine, std::string origin, const std::string& fll);

  std::unique_ptr<fl::Engine> engine_;
  std::string origin_;
  fl::InputVariable* left_front_ = nullptr;
  fl::InputVariable* right_front_ = nullptr;
  fl::InputVariable* front_ = nullptr;
  fl::InputVariable* goal_bearing_ = nullptr;
  fl::OutputVariable* left_wheel_ = nullptr;
  fl::OutputVariable* right_wheel_ = nullptr;
};

}  // namespace pmesh::fuzzy
