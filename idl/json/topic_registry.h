// The registry of mesh topics by name: for each topic its type, QoS kind and type descriptor,
// and type-erased ways to create a reader or writer and to turn samples into JSON and back.
// pmesh-topic works through it, so it handles every topic without knowing any type; tests use
// it the same way.
#pragma once

#include <dds/dds.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "idl/runtime/endpoint_status.h"
#include "idl/runtime/participant.h"
#include "idl/runtime/qos_profile.h"
#include "idl/runtime/reader.h"

namespace pmesh::json {

// One sample of some topic type that owns its memory (decoded from JSON).
class AnySample {
 public:
  virtual ~AnySample() = default;
  virtual void* data() = 0;
  virtual const void* data() const = 0;
  // The fields every mesh sample has.
  virtual uint64_t& seq() = 0;
  virtual int64_t& stamp_ns() = 0;
  virtual std::string_view robot() const = 0;
};

// A received sample, valid only during the callback that is given it.
struct SampleView {
  const void* data;  // the typed sample; the topic's to_json turns it into JSON
  const dds_sample_info_t& info;
  uint64_t seq;
  int64_t stamp_ns;
  std::string_view robot;
};

class AnyReader {
 public:
  virtual ~AnyReader() = default;
  // Waits up to `timeout` for data, then calls fn for every valid sample (of the reader's robot,
  // when it has one); returns how many. Sequence gaps are counted as in Reader<T>.
  virtual std::size_t take_each(const std::function<void(const SampleView&)>& fn,
                                std::chrono::nanoseconds timeout) = 0;
  virtual ReaderStatus status() const = 0;
  virtual bool wait_for_writers(uint32_t count, std::chrono::nanoseconds timeout) const = 0;
  virtual const QosSettings& qos() const = 0;
};

class AnyWriter {
 public:
  virtual ~AnyWriter() = default;
  // As Writer<T>::write: stamps seq, stamp_ns when 0 and robot when empty (in `sample`), then
  // publishes. Throws std::invalid_argument when `sample` is of another topic's type.
  virtual void write(AnySample& sample) = 0;
  virtual bool wait_for_readers(uint32_t count, std::chrono::nanoseconds timeout) const = 0;
  virtual bool wait_for_acks(std::chrono::nanoseconds timeout) const = 0;
  virtual WriterStatus status() const = 0;
  virtual const QosSettings& qos() const = 0;
};

struct TopicEntry {
  std::string_view name;       // topic name, e.g. "SonarScan"
  std::string_view type_name;  // the DDS type name, e.g. "pmesh::SonarScan"
  QosKind qos_kind;
  std::chrono::nanoseconds nominal_period;
  const dds_topic_descriptor_t* descriptor;
  std::function<std::unique_ptr<AnyReader>(Participant&, ReaderOptions)> create_reader;
  std::function<std::unique_ptr<AnyWriter>(Participant&, std::optional<QosSettings>)> create_writer;
  std::function<nlohmann::ordered_json(const void* sample)> to_json;
  // Throws JsonError naming the field that is wrong.
  std::function<std::unique_ptr<AnySample>(const nlohmann::ordered_json&)> from_json;

  // The topic's profile (the top-level README's table) before any override.
  QosSettings default_qos() const { return pmesh::default_qos(qos_kind, nominal_period); }
};

// Every mesh topic, sorted by name.
std::span<const TopicEntry> topic_registry();

// The topic called `name`, or nullptr.
const TopicEntry* find_topic(std::string_view name);

// The names of all topics, comma-separated, for error messages.
std::string topic_names();

}  // namespace pmesh::json
