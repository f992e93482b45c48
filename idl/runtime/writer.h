// Writer<T>: publishes samples of one mesh topic with the topic's QoS profile.
//
// write() stamps what every mesh sample carries: the writer's own sequence number (1, 2, ...),
// the source timestamp when the caller left it 0, and the participant's robot name when the
// caller left it empty. It stamps a shallow copy, so the caller's sample stays as it was (and may
// be const); the stamp written comes back. write_raw() sends the sample exactly as given.
#pragma once

#include <atomic>
#include <chrono>
#include <optional>
#include <string>
#include <thread>

#include "idl/runtime/clock.h"
#include "idl/runtime/endpoint_status.h"
#include "idl/runtime/idl_fields.h"
#include "idl/runtime/topic.h"

namespace pmesh {

// What write() put on a sample.
struct WriteStamp {
  uint64_t seq = 0;
  int64_t stamp_ns = 0;
};

template <MeshSample T>
class Writer {
 public:
  explicit Writer(Participant& participant, std::optional<QosSettings> qos = std::nullopt)
      : topic_(participant), qos_(qos.value_or(topic_.qos())) {
    auto dds_qos = make_dds_qos(qos_);
    writer_ = Entity(
        check_dds(dds_create_writer(participant.handle(), topic_.handle(), dds_qos.get(), nullptr),
                  "creating writer for " + std::string(Topic<T>::name())));
  }

  // Publishes `sample` with seq (always), stamp_ns (when 0) and robot (when empty) filled in.
  // The copy is shallow: sequences still point at the caller's buffers while DDS serialises.
  WriteStamp write(const T& sample) {
    T stamped = sample;
    stamped.seq = next_seq_.fetch_add(1) + 1;
    if (stamped.stamp_ns == 0) stamped.stamp_ns = now_ns();
    if (stamped.robot[0] == '\0') set_text(stamped.robot, topic_.participant().robot());
    write_raw(stamped);
    return {stamped.seq, stamped.stamp_ns};
  }

  // Publishes the sample as it is.
  void write_raw(const T& sample) {
    check_dds(dds_write(writer_.get(), &sample), "writing " + std::string(Topic<T>::name()));
    written_.fetch_add(1, std::memory_order_relaxed);
  }

  // Blocks until at least `count` readers match or `timeout` passes; true when they matched.
  bool wait_for_readers(uint32_t count, std::chrono::nanoseconds timeout) const {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (status().matched_readers < count) {
      if (std::chrono::steady_clock::now() >= until) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
  }

  // Blocks until every matched reliable reader acknowledged what was written, or `timeout`
  // passes; true when all was acknowledged. A short-lived writer (a tool) calls it before exiting.
  bool wait_for_acks(std::chrono::nanoseconds timeout) const {
    return dds_wait_for_acks(writer_.get(), timeout.count()) == DDS_RETCODE_OK;
  }

  WriterStatus status() const {
    WriterStatus s = internal::cyclone_writer_status(writer_.get());
    s.samples_written = written_.load(std::memory_order_relaxed);
    return s;
  }

  uint64_t last_seq() const { return next_seq_.load(); }
  const QosSettings& qos() const { return qos_; }
  dds_entity_t handle() const { return writer_.get(); }

 private:
  Topic<T> topic_;
  QosSettings qos_;
  Entity writer_;  // declared after the topic: deleted before it
  std::atomic<uint64_t> next_seq_{0};
  std::atomic<uint64_t> written_{0};
};

}  // namespace pmesh
