// PingPong<T>: one side of a two-process round trip over a mesh topic. The ping side writes a
// sample keyed "bench-ping" and waits for the pong side to write it back keyed "bench-pong";
// the pong side echoes every ping it takes. Both use the topic's QoS profile, as the mesh does.
#pragma once

#include <chrono>
#include <optional>

#include "idl/runtime/idl_fields.h"
#include "idl/runtime/reader.h"
#include "idl/runtime/writer.h"

namespace pmesh::bench {

inline constexpr const char* kPingKey = "bench-ping";
inline constexpr const char* kPongKey = "bench-pong";

template <typename T>
class PingSide {
 public:
  explicit PingSide(Participant& participant)
      : writer_(participant), reader_(participant, {.qos = std::nullopt, .robot = kPongKey}) {}

  bool wait_for_peer(std::chrono::nanoseconds timeout) {
    return writer_.wait_for_readers(1, timeout) && reader_.wait_for_writers(1, timeout);
  }

  // One round trip of `sample`: its time, or nullopt when no echo came within `timeout` (a
  // best-effort sample or its echo was lost).
  std::optional<std::chrono::nanoseconds> round_trip(T& sample, std::chrono::nanoseconds timeout) {
    set_text(sample.robot, kPingKey);
    sample.stamp_ns = 0;
    const auto start = std::chrono::steady_clock::now();
    const uint64_t sent = writer_.write(sample).seq;
    const auto until = start + timeout;
    bool back = false;
    while (!back) {
      const auto now = std::chrono::steady_clock::now();
      if (now >= until) return std::nullopt;
      reader_.take_each(
          [&](const T& echo, const dds_sample_info_t&) { back = back || echo.seq == sent; },
          until - now);
    }
    return std::chrono::steady_clock::now() - start;
  }

 private:
  Writer<T> writer_;
  Reader<T> reader_;
};

template <typename T>
class PongSide {
 public:
  explicit PongSide(Participant& participant)
      : writer_(participant), reader_(participant, {.qos = std::nullopt, .robot = kPingKey}) {}

  // Echoes what arrived within `timeout`; returns how many.
  std::size_t echo(std::chrono::nanoseconds timeout) {
    return reader_.take_each(
        [&](const T& ping, const dds_sample_info_t&) {
          T pong =
              ping;  // shallow: the sequences still point into the loan, valid during the write
          set_text(pong.robot, kPongKey);
          writer_.write_raw(pong);
        },
        timeout);
  }

 private:
  Writer<T> writer_;
  Reader<T> reader_;
};

}  // namespace pmesh::bench
