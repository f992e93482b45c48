#include "services/fuzzy_controller/fuzzy_engine.h"

#include <fl/Headers.h>

#include <sstream>

#include "idl/validation/bounded_file.h"
#include "services/fuzzy_controller/internal/fll_checks.h"
#include "services/fuzzy_controller/internal/fll_diagnostics.h"

namespace pmesh::fuzzy {
namespace {

std::string read_file(const std::string& path) {
  try {
    return validation::read_bounded_file(path, validation::kMaxRuleBaseBytes, "rule base");
  } catch (const validation::FileLimitError& e) {
    throw RuleBaseError(e.what());
  }
}

// fuzzylite messages end with a newline and a backtrace-like "{at ...}" suffix; keep the first
// line.
std::string first_line(const std::string& message) {
  std::string line = message.substr(0, message.find('\n'));
  const auto at = line.find(" {at ");
  if (at != std::string::npos) line.erase(at);
  // fuzzylite prefixes its messages with " (line-in-its-source):"; that line is not the file's.
  if (line.rfind(" (", 0) == 0) {
    const auto close = line.find("):");
    if (close != std::string::npos) line.erase(0, close + 2);
  }
  return line;
}

}  // namespace

FuzzyEngine FuzzyEngine::from_file(const std::string& path) {
  return from_text(read_file(path), path);
}

FuzzyEngine FuzzyEngine::from_text(const std::string& fll, const std::string& origin) {
  // fuzzylite prints rule-loading problems to stdout; they are reported here as errors instead.
  fl::fuzzylite::setLogging(false);
  std::unique_ptr<fl::Engine> engine;
  try {
    fl::FllImporter importer;
    engine.reset(importer.fromString(fll));
  } catch (const std::exception& e) {
    std::string where = origin;
    if (const auto problem = internal::locate_fll_problem(fll)) {
      where += ":" + std::to_string(problem->line) + " ('" + problem->text + "')";
    }
    throw RuleBaseError(where + ": " + first_line(e.what()));
  }
  return FuzzyEngine(std::move(engine), origin, fll);
}

FuzzyEngine::FuzzyEngine(std::unique_ptr<fl::Engine> engine, std::string origin,
                         const std::string& fll)
    : engine_(std::move(engine)), origin_(std::move(origin)) {
  auto input = [&](const char* name) -> fl::InputVariable* {
    if (!engine_->hasInputVariable(name)) {
      throw RuleBaseError(origin_ + ": the rule base has no InputVariable '" + name + "'");
    }
    return engine_->getInputVariable(name);
  };
  auto output = [&](const char* name) -> fl::OutputVariable* {
    if (!engine_->hasOutputVariable(name)) {
      throw RuleBaseError(origin_ + ": the rule base has no OutputVariable '" + name + "'");
    }
    return engine_->getOutputVariable(name);
  };
  left_front_ = input(kLeftFront);
  right_front_ = input(kRightFront);
  front_ = input(kFront);
  if (engine_->hasInputVariable(kGoalBearing))
    goal_bearing_ = engine_->getInputVariable(kGoalBearing);
  left_wheel_ = output(kLeftWheel);
  right_wheel_ = output(kRightWheel);
  internal::check_fll_numbers(*engine_, fll, origin_);
  std::string status;
  if (!engine_->isReady(&status)) {
    std::string summary;
    std::istringstream lines(status);
    for (std::string line; std::getline(lines, line);) {
      if (line.empty()) continue;
      if (!summary.empty()) summary += "; ";
      summary += line;
    }
    throw RuleBaseError(origin_ + ": the engine is not ready: " + summary);
  }
  // The importer keeps a rule it cannot parse, unloaded; loading it again gives the reason.
  std::size_t rules = 0;
  for (std::size_t i = 0; i < engine_->numberOfRuleBlocks(); ++i) {
    fl::RuleBlock* block = engine_->getRuleBlock(i);
    for (std::size_t r = 0; r < block->numberOfRules(); ++r) {
      fl::Rule* rule = block->getRule(r);
      if (!rule->isLoaded()) {
        std::string why = "cannot be loaded";
        try {
          rule->load(engine_.get());
        } catch (const std::exception& e) {
          why = first_line(e.what());
        }
        const int line = internal::line_containing(fll, rule->getText());
        const std::string where = line > 0 ? origin_ + ":" + std::to_string(line) : origin_;
        throw RuleBaseError(where + ": rule '" + rule->getText() + "': " + why);
      }
      ++rules;
    }
  }
  if (rules == 0) throw RuleBaseError(origin_ + ": the rule base has no rules");
}

FuzzyEngine::FuzzyEngine(FuzzyEngine&&) noexcept = default;
FuzzyEngine& FuzzyEngine::operator=(FuzzyEngine&&) noexcept = default;
FuzzyEngine::~FuzzyEngine() = default;

bool FuzzyEngine::ready() const {
  return engine_ && engine_->isReady();
}

std::string FuzzyEngine::name() const {
  return engine_->getName();
}

double FuzzyEngine::input_min() const {
  return front_->getMinimum();
}
double FuzzyEngine::input_max() const {
  return front_->getMaximum();
}

std::size_t FuzzyEngine::rule_count() const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < engine_->numberOfRuleBlocks(); ++i)
    n += engine_->getRuleBlock(i)->numberOfRules();
  return n;
}

EngineResult FuzzyEngine::evaluate(const EngineInputs& inputs) {
  left_front_->setValue(inputs.left_front_m);
  right_front_->setValue(inputs.right_front_m);
  front_->setValue(inputs.front_m);
  if (goal_bearing_) goal_bearing_->setValue(inputs.goal_bearing_rad);
  engine_->process();
  EngineResult result;
  result.left_mps = left_wheel_->getValue();
  result.right_mps = right_wheel_->getValue();
  result.rules.reserve(rule_count());
  for (std::size_t i = 0; i < engine_->numberOfRuleBlocks(); ++i) {
    fl::RuleBlock* block = engine_->getRuleBlock(i);
    for (std::size_t r = 0; r < block->numberOfRules(); ++r) {
      const fl::Rule* rule = block->getRule(r);
      result.rules.push_back({rule->getText(), rule->getActivationDegree()});
    }
  }
  return result;
}

}  // namespace pmesh::fuzzy
