// Reader<T>: receives samples of one mesh topic with the topic's QoS profile.
//
// Three ways to read, as services need them:
//   take_each(fn, timeout)  wait up to `timeout` for data, then call fn(data, info) for each sample
//   take() / wait(timeout)  take what is there now as LoanedSamples, or just wait for data
//   on_data(fn)             call fn(reader) from Cyclone's thread whenever data arrives
// A reader may be limited to one robot's samples (ReaderOptions::robot); the others are dropped.
// The reader counts gaps in each writer's sequence numbers as lost samples.
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "idl/runtime/endpoint_status.h"
#include "idl/runtime/idl_fields.h"
#include "idl/runtime/loaned_samples.h"
#include "idl/runtime/topic.h"

namespace pmesh {

struct ReaderOptions {
  std::optional<QosSettings> qos;  // none: the topic's profile with the process's overrides
  std::string robot;               // non-empty: only this robot's samples
};

template <MeshSample T>
class Reader {
 public:
  using Callback = std::function<void(Reader&)>;

  explicit Reader(Participant& participant, ReaderOptions options = {})
      : topic_(participant),
        options_(std::move(options)),
        qos_(options_.qos.value_or(topic_.qos())) {
    auto dds_qos = make_dds_qos(qos_);
    reader_ = Entity(
        check_dds(dds_create_reader(participant.handle(), topic_.handle(), dds_qos.get(), nullptr),
                  "creating reader for " + std::string(Topic<T>::name())));
    waitset_ = Entity(check_dds(dds_create_waitset(participant.handle()), "creating waitset"));
    condition_ = Entity(check_dds(dds_create_readcondition(reader_.get(), DDS_ANY_STATE),
                                  "creating read condition"));
    check_dds(dds_waitset_attach(waitset_.get(), condition_.get(), 0), "attaching read condition");
  }

  ~Reader() {
    // The reader goes first, so no listener can run into a callback being destroyed.
    condition_.reset();
    waitset_.reset();
    reader_.reset();
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  // Waits until data is available or `timeout` passes; true when data is there.
  bool wait(std::chrono::nanoseconds timeout) {
    const dds_return_t n = dds_waitset_wait(waitset_.get(), nullptr, 0, timeout.count());
    return n > 0;
  }

  // Takes what is available now (up to LoanedSamples::kMaxSamples), without filtering or counting.
  LoanedSamples<T> take() { return LoanedSamples<T>(reader_.get()); }

  // Waits up to `timeout` for data, then calls fn(const T&, const dds_sample_info_t&) for every
  // valid sample of the reader's robot. Returns how many samples fn saw.
  template <typename Fn>
  std::size_t take_each(Fn&& fn, std::chrono::nanoseconds timeout = std::chrono::nanoseconds(0)) {
    if (timeout.count() > 0 && !wait(timeout)) return 0;
    std::size_t seen = 0;
    for (;;) {
      LoanedSamples<T> samples = take();
      if (samples.empty()) break;
      for (const auto& s : samples) {
        if (!accept(s.data, s.info)) continue;
        fn(s.data, s.info);
        ++seen;
      }
      if (samples.size() < LoanedSamples<T>::kMaxSamples) break;
    }
    return seen;
  }

  // Calls `callback` from Cyclone's listener thread whenever data arrives; the callback then
  // takes. Keep it short and thread-safe. Replaces any earlier callback; nullptr removes it.
  void on_data(Callback callback) {
    const bool enable = static_cast<bool>(callback);
    {
      std::lock_guard lock(callback_mutex_);
      callback_ = std::move(callback);
    }
    // Outside the lock: Cyclone may wait here for a listener call that is taking the lock.
    if (!enable) {
      dds_set_listener(reader_.get(), nullptr);
      return;
    }
    dds_listener_t* listener = dds_create_listener(this);
    dds_lset_data_available(listener, &Reader::on_data_available);
    dds_set_listener(reader_.get(), listener);
    dds_delete_listener(listener);
  }

  ReaderStatus status() const {
    ReaderStatus s = internal::cyclone_reader_status(reader_.get());
    std::lock_guard lock(accounting_mutex_);
    s.samples_received = received_;
    s.samples_lost += gaps_;
    return s;
  }

  // Blocks until at least `count` writers match or `timeout` passes; true when they matched.
  bool wait_for_writers(uint32_t count, std::chrono::nanoseconds timeout) const {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (status().matched_writers < count) {
      if (std::chrono::steady_clock::now() >= until) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
  }

  const QosSettings& qos() const { return qos_; }
  dds_entity_t handle() const { return reader_.get(); }

 private:
  // Robot filter and sequence accounting for one valid sample.
  bool accept(const T& data, const dds_sample_info_t& info) {
    if (!options_.robot.empty() && text_of(data.robot) != options_.robot) return false;
    std::lock_guard lock(accounting_mutex_);
    ++received_;
    uint64_t& last = last_seq_[info.publication_handle];
    if (last != 0 && data.seq > last + 1) gaps_ += data.seq - last - 1;
    if (data.seq > last) last = data.seq;
    return true;
  }

  static void on_data_available(dds_entity_t, void* arg) {
    auto* self = static_cast<Reader*>(arg);
    std::lock_guard lock(self->callback_mutex_);
    if (self->callback_) self->callback_(*self);
  }

  Topic<T> topic_;
  ReaderOptions options_;
  QosSettings qos_;
  // Recursive: a callback that writes to a topic this process also reads can be re-entered on
  // the same thread, because Cyclone delivers local samples synchronously from the write.
  std::recursive_mutex callback_mutex_;
  Callback callback_;
  mutable std::mutex accounting_mutex_;
  std::map<dds_instance_handle_t, uint64_t> last_seq_;
  uint64_t received_ = 0;
  uint64_t gaps_ = 0;
  Entity reader_;
  Entity waitset_;
  Entity condition_;
};

}  // namespace pmesh
