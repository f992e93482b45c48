#include "tests/bench/mesh_runtime/ddsperf_run.h"

#include <chrono>
#include <regex>
#include <sstream>

#include "tests/support/child_process.h"

namespace pmesh::bench {

std::optional<DdsperfFigure> run_ddsperf(const std::string& ddsperf, const std::string& config_xml,
                                         int domain, int bytes, const std::string& mode,
                                         int seconds, std::string& error) {
  const std::vector<std::string> env{"CYCLONEDDS_URI=file://" + config_xml};
  const std::string d = std::to_string(domain);
  // The pong outlives the ping by a little; -D bounds both even if this process dies.
  testing::ChildProcess pong({ddsperf, "-i", d, "-D", std::to_string(seconds + 3), "pong", mode},
                             env);
  testing::ChildProcess ping({ddsperf, "-i", d, "-D", std::to_string(seconds), "ping", "size",
                              std::to_string(bytes), mode},
                             env);
  if (!ping.wait(std::chrono::seconds(seconds + 20))) {
    error = "ddsperf ping did not finish";
    return std::nullopt;
  }
  pong.stop(std::chrono::milliseconds(500));
  // e.g. "[27317] 3.000  vm:27316 size 12 mean 14.772us min 10.374us 50% 11.882us 90% 13.360us
  //       99% 26.585us max 4674.699us cnt 33654"
  static const std::regex line(R"(size (\d+) .* 50% ([0-9.]+)us .* 99% ([0-9.]+)us .* cnt (\d+))");
  std::optional<DdsperfFigure> figure;
  std::istringstream out(ping.stdout_text());
  for (std::string text; std::getline(out, text);) {
    std::smatch m;
    if (std::regex_search(text, m, line))
      figure = DdsperfFigure{std::stod(m[2]), std::stod(m[3]), std::stol(m[4])};
  }
  if (!figure)
    error = "no latency line in ddsperf's output: " + ping.stdout_text() + ping.stderr_text();
  return figure;
}

}  // namespace pmesh::bench
