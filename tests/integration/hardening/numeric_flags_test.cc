// Every numeric flag of every program, found from its --help (so a new flag is covered without
// editing this test), must show its accepted range, and must refuse nan, inf, -inf, a negative
// number, zero and a huge value with a message naming the flag, unless the value is inside the
// documented range, in which case it must be accepted. "FLAG VALUE --help" is how the test asks
// the parser alone: CLI11 validates every given value before it honours --help.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <future>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "idl/validation/checked_number.h"
#include "tests/support/child_process.h"
#include "tests/support/test_environment.h"

namespace pmesh {
namespace {

using namespace std::chrono_literals;

struct Program {
  std::string name;
  std::vector<std::string> before;  // subcommand and positionals the flags follow
};

struct NumericFlag {
  std::string name;
  int count = 1;                           // values the flag takes at once (--eval takes 3)
  std::optional<validation::Range> range;  // from "within [a, b]"; none: a set of members
  std::string help_line;
};

const std::vector<Program>& programs() {
  static const std::vector<Program> list = {
      {"pioneer-sim", {}},
      {"avoid-metrics", {}},
      {"sip-bridge", {}},
      {"fuzzy-controller", {}},
      {"pioneer-dashboard", {}},
      {"stereo-depth", {}},
      {"stereo-camera", {}},
      {"stereo-calibrate", {}},
      {"stereo-accuracy", {}},
      {"pmesh-topic", {}},
      {"pmesh-topic", {"pub", "WheelCommand", "{}"}},
      {"pmesh-topic", {"echo", "SonarScan"}},
      {"pmesh-topic", {"hz", "SonarScan"}},
      {"pmesh-probe", {}},
  };
  return list;
}

testing::RunResult run(const Program& p, const std::vector<std::string>& args) {
  std::vector<std::string> argv{testing::program(p.name)};
  argv.insert(argv.end(), p.before.begin(), p.before.end());
  argv.insert(argv.end(), args.begin(), args.end());
  return testing::run_program(argv, 60s);
}

double parse_bound(const std::string& text) {
  return std::stod(text);
}

// The numeric flags in a --help text. CLI11 prints "  --name TYPE[:VALIDATOR][=DEFAULT]  help";
// TYPE is INT, UINT or FLOAT for numbers, with " x N" when N values go together.
std::vector<NumericFlag> numeric_flags(const std::string& help) {
  static const std::regex option(R"(^\s+(?:-\w,)?(--[a-z0-9-]+)\s+(INT|UINT|FLOAT)\b(.*)$)");
  static const std::regex range(R"(within ([\[(])([-+0-9.e]+), ([-+0-9.e]+)([\])]))");
  static const std::regex count(R"( x (\d+)(\s|$))");
  std::vector<NumericFlag> flags;
  std::istringstream lines(help);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (!std::regex_match(line, m, option)) continue;
    NumericFlag f;
    f.name = m[1];
    f.help_line = line;
    const std::string rest = m[3];
    std::smatch c;
    if (std::regex_search(rest, c, count)) f.count = std::stoi(c[1]);
    std::smatch r;
    if (std::regex_search(rest, r, range)) {
      validation::Range rr;
      rr.min = parse_bound(r[2]);
      rr.max = parse_bound(r[3]);
      rr.min_open = r[1] == "(";
      rr.max_open = r[4] == ")";
      f.range = rr;
    } else if (rest.find(":{") == std::string::npos) {
      ADD_FAILURE() << "numeric flag without a checked range: " << line;
      continue;
    }
    flags.push_back(f);
  }
  return flags;
}

struct Case {
  const Program* program;
  NumericFlag flag;
  std::string value;
  bool accept;
};

TEST(NumericFlags, EveryProgramsFlagsRefuseWhatIsOutsideTheirRange) {
  const std::vector<std::pair<std::string, double>> values = {
      {"nan", std::nan("")}, {"inf", INFINITY}, {"-inf", -INFINITY}, {"-1", -1}, {"0", 0},
      {"1e300", 1e300}};
  std::vector<Case> cases;
  for (const Program& p : programs()) {
    const testing::RunResult help = run(p, {"--help"});
    ASSERT_EQ(help.exit_code, 0) << p.name << ": " << help.err;
    const auto flags = numeric_flags(help.out);
    EXPECT_FALSE(flags.empty()) << p.name;
    for (const NumericFlag& f : flags) {
      // The common flags are the same code in every program: checked once, in pmesh-topic.
      if (f.name == "--domain" && (p.name != "pmesh-topic" || !p.before.empty())) continue;
      for (const auto& [text, number] : values) {
        const bool accept = f.range && f.range->contains(number);
        cases.push_back({&p, f, text, accept});
      }
    }
  }
  // In batches side by side: a few hundred runs of programs that only parse their flags.
  std::size_t refused = 0, accepted = 0;
  for (std::size_t start = 0; start < cases.size(); start += 8) {
    std::vector<std::future<testing::RunResult>> running;
    for (std::size_t i = start; i < std::min(cases.size(), start + 8); ++i) {
      const Case& c = cases[i];
      // "--flag=-inf": as a word of its own, "-inf" would read as short options.
      std::vector<std::string> args{c.flag.name + "=" + c.value};
      for (int k = 1; k < c.flag.count; ++k)
        args.push_back(c.value);
      args.push_back("--help");
      running.push_back(
          std::async(std::launch::async, [&c, args] { return run(*c.program, args); }));
    }
    for (std::size_t i = start; i < std::min(cases.size(), start + 8); ++i) {
      const Case& c = cases[i];
      const testing::RunResult r = running[i - start].get();
      const std::string what = c.program->name + " " +
                               (c.program->before.empty() ? "" : c.program->before[0] + " ") +
                               c.flag.name + " " + c.value;
      if (c.accept) {
        ++accepted;
        EXPECT_EQ(r.exit_code, 0) << what << " should be accepted (" << c.flag.help_line
                                  << "): " << r.err;
      } else {
        ++refused;
        EXPECT_NE(r.exit_code, 0) << what << " was accepted";
        if (c.flag.count == 1 || c.value[0] != '-') {
          EXPECT_NE(r.err.find(c.flag.name), std::string::npos)
              << what << ": the message does not name the flag: " << r.err;
        }
        EXPECT_EQ(r.err.find("Segmentation"), std::string::npos) << what;
      }
    }
  }
  EXPECT_GT(refused, 200u);
  std::printf("%zu flag values refused, %zu accepted as in range\n", refused, accepted);
}

TEST(NumericFlags, TheEmergencyStopCannotBeSwitchedOff) {
  for (const char* v : {"nan", "0", "-0.2", "inf"}) {
    const std::string flag = std::string("--emergency-stop=") + v;
    const auto r =
        testing::run_program({testing::program("fuzzy-controller"), flag, "--eval", "1", "1", "1"});
    EXPECT_EQ(r.exit_code, 105) << v << ": " << r.err;  // CLI11's validation error
    EXPECT_NE(r.err.find("--emergency-stop: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("within [0.1, 5] m"), std::string::npos) << r.err;
  }
  const auto empty = testing::run_program(
      {testing::program("fuzzy-controller"), "--emergency-sonars", "", "--eval", "1", "1", "1"});
  EXPECT_NE(empty.exit_code, 0) << empty.out;
}

TEST(NumericFlags, ACommandTimeoutOfNanIsRefused) {
  const auto r = testing::run_program({testing::program("sip-bridge"), "--command-timeout", "nan"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--command-timeout: nan is not a finite number within [0.05, 60] s"),
            std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace pmesh
