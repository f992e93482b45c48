#include "idl/json/topic_registry.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "idl/json/topic_json.h"
#include "idl/runtime/owned_sample.h"
#include "idl/runtime/writer.h"

namespace pmesh::json {
namespace {

template <typename T>
class TypedSample final : public AnySample {
 public:
  explicit TypedSample(OwnedSample<T> sample) : sample_(std::move(sample)) {}
  void* data() override { return &sample_.get(); }
  const void* data() const override { return &sample_.get(); }
  uint64_t& seq() override { return sample_->seq; }
  int64_t& stamp_ns() override { return sample_->stamp_ns; }
  std::string_view robot() const override { return text_of(sample_->robot); }

 private:
  OwnedSample<T> sample_;
};

template <typename T>
class TypedReader final : public AnyReader {
 public:
  TypedReader(Participant& participant, ReaderOptions options)
      : reader_(participant, std::move(options)) {}
  std::size_t take_each(const std::function<void(const SampleView&)>& fn,
                        std::chrono::nanoseconds timeout) override {
    return reader_.take_each(
        [&](const T& s, const dds_sample_info_t& info) {
          fn(SampleView{&s, info, s.seq, s.stamp_ns, text_of(s.robot)});
        },
        timeout);
  }
  ReaderStatus status() const override { return reader_.status(); }
  bool wait_for_writers(uint32_t count, std::chrono::nanoseconds timeout) const override {
    return reader_.wait_for_writers(count, timeout);
  }
  const QosSettings& qos() const override { return reader_.qos(); }

 private:
  Reader<T> reader_;
};

template <typename T>
class TypedWriter final : public AnyWriter {
 public:
  TypedWriter(Participant& participant, std::optional<QosSettings> qos)
      : writer_(participant, std::move(qos)) {}
  void write(AnySample& sample) override {
    auto* typed = dynamic_cast<TypedSample<T>*>(&sample);
    if (typed == nullptr) {
      throw std::invalid_argument("a sample of another type given to the " +
                                  std::string(TopicTraits<T>::name) + " writer");
    }
    writer_.write(*static_cast<T*>(typed->data()));
  }
  bool wait_for_readers(uint32_t count, std::chrono::nanoseconds timeout) const override {
    return writer_.wait_for_readers(count, timeout);
  }
  bool wait_for_acks(std::chrono::nanoseconds timeout) const override {
    return writer_.wait_for_acks(timeout);
  }
  WriterStatus status() const override { return writer_.status(); }
  const QosSettings& qos() const override { return writer_.qos(); }

 private:
  Writer<T> writer_;
};

template <typename T>
TopicEntry make_entry() {
  using Traits = TopicTraits<T>;
  TopicEntry e{
      .name = Traits::name,
      .type_name = Traits::descriptor()->m_typename,
      .qos_kind = Traits::qos_kind,
      .nominal_period = Traits::nominal_period,
      .descriptor = Traits::descriptor(),
      .create_reader = [](Participant& p, ReaderOptions o) -> std::unique_ptr<AnyReader> {
        return std::make_unique<TypedReader<T>>(p, std::move(o));
      },
      .create_writer = [](Participant& p,
                          std::optional<QosSettings> q) -> std::unique_ptr<AnyWriter> {
        return std::make_unique<TypedWriter<T>>(p, std::move(q));
      },
      .to_json = [](const void* sample) { return sample_to_json(*static_cast<const T*>(sample)); },
      .from_json = [](const nlohmann::ordered_json& j) -> std::unique_ptr<AnySample> {
        return std::make_unique<TypedSample<T>>(sample_from_json<T>(j));
      },
  };
  return e;
}

std::vector<TopicEntry> build_registry() {
  // One line per topic type.
  std::vector<TopicEntry> entries{
      make_entry<pmesh_ControllerTrace>(), make_entry<pmesh_RobotState>(),
      make_entry<pmesh_ServiceStatus>(),   make_entry<pmesh_SimTruth>(),
      make_entry<pmesh_SonarScan>(),       make_entry<pmesh_StereoFrame>(),
      make_entry<pmesh_StereoObstacle>(),  make_entry<pmesh_WheelCommand>(),
  };
  std::sort(entries.begin(), entries.end(),
            [](const auto& a, const auto& b) { return a.name < b.name; });
  return entries;
}

}  // namespace

std::span<const TopicEntry> topic_registry() {
  static const std::vector<TopicEntry> entries = build_registry();
  return entries;
}

const TopicEntry* find_topic(std::string_view name) {
  for (const auto& e : topic_registry()) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

std::string topic_names() {
  std::string out;
  for (const auto& e : topic_registry())
    out += (out.empty() ? "" : ", ") + std::string(e.name);
  return out;
}

}  // namespace pmesh::json
