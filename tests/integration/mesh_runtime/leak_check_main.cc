// A small workout of the mesh runtime for valgrind's leak check (CTest runs it under
// valgrind --leak-check=full --error-exitcode=1): participants, topics, readers and writers
// created and destroyed, samples written and taken as loans, callbacks, discovery, and samples
// decoded from JSON that own their sequences (also when decoding fails half-way).
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "idl/json/topic_json.h"
#include "idl/json/topic_registry.h"
#include "idl/runtime/discovery.h"
#include "idl/runtime/reader.h"
#include "idl/runtime/writer.h"

using namespace std::chrono_literals;

int main() {
  const char* domain_env = std::getenv("PMESH_TEST_DOMAIN");
  pmesh::ParticipantConfig config;
  config.domain_id = domain_env ? std::atoi(domain_env) : 200;
  config.robot = "leak-check";
  int received = 0;
  for (int round = 0; round < 2; ++round) {
    pmesh::Participant participant(config);
    pmesh::Discovery discovery(participant);
    pmesh::Writer<pmesh_SonarScan> writer(participant);
    pmesh::Reader<pmesh_SonarScan> reader(participant,
                                          {.qos = std::nullopt, .robot = "leak-check"});
    pmesh::Reader<pmesh_SonarScan> callback_reader(participant);
    std::atomic<int> callbacks{0};
    callback_reader.on_data([&](pmesh::Reader<pmesh_SonarScan>& r) {
      r.take_each([&](const pmesh_SonarScan&, const dds_sample_info_t&) { ++callbacks; });
    });
    writer.wait_for_readers(2, 10s);
    // A sample decoded from JSON owns its readings; it is written, then freed.
    auto scan = pmesh::json::sample_from_json<pmesh_SonarScan>(pmesh::json::parse_json_text(
        R"({"readings": [{"index": 1, "range_m": 0.5}, {"index": 2, "range_m": 1.5}]})"));
    for (int i = 0; i < 20; ++i) {
      writer.write(*scan);
      reader.take_each([&](const pmesh_SonarScan& s,
                           const dds_sample_info_t&) { received += s.readings._length > 0; },
                       50ms);
    }
    // Loans taken and given back without the callback form.
    writer.write(*scan);
    reader.wait(500ms);
    { auto loans = reader.take(); }
    (void)discovery.endpoints();
    callback_reader.on_data(nullptr);
    // Type-erased endpoints and samples, as pmesh-topic uses them, including a failed decode.
    const auto* entry = pmesh::json::find_topic("StereoFrame");
    auto any_writer = entry->create_writer(participant, std::nullopt);
    auto any_reader = entry->create_reader(participant, {});
    auto frame = entry->from_json(
        nlohmann::ordered_json{{"left", "AAECAw=="}, {"right", "BAUGBw=="}, {"width", 2}});
    any_writer->write(*frame);
    any_reader->take_each([&](const pmesh::json::SampleView& v) { (void)entry->to_json(v.data); },
                          200ms);
    try {
      (void)entry->from_json(nlohmann::ordered_json{{"left", "AAECAw=="}, {"right", 5}});
    } catch (const pmesh::json::JsonError&) {
    }
  }
  std::printf("leak check: %d samples received\n", received);
  return received > 0 ? 0 : 3;
}
