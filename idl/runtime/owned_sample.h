// OwnedSample<T>: one sample of a mesh topic that owns the memory of its sequences (a sample
// decoded from JSON, a test fixture), freed by Cyclone's own sample free when it dies, so that
// nothing leaks. Samples taken from a reader are loans instead (LoanedSamples).
#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>

#include "idl/runtime/topic_traits.h"

namespace pmesh {

// Gives `seq` `n` zeroed elements in memory the sequence owns (_release = true), so that freeing
// the sample that contains it frees them too. Memory the sequence owned before is freed first.
template <typename Seq>
void allocate_elements(Seq& seq, uint32_t n) {
  using Element = std::remove_pointer_t<decltype(seq._buffer)>;
  if (seq._release && seq._buffer != nullptr) dds_free(seq._buffer);
  seq._buffer = nullptr;
  if (n > 0) {
    seq._buffer = static_cast<Element*>(dds_alloc(n * sizeof(Element)));
    std::memset(static_cast<void*>(seq._buffer), 0, n * sizeof(Element));
  }
  seq._length = n;
  seq._maximum = n;
  seq._release = true;
}

template <typename T>
class OwnedSample {
 public:
  OwnedSample() { std::memset(static_cast<void*>(&sample_), 0, sizeof sample_); }
  ~OwnedSample() { free_contents(); }
  OwnedSample(const OwnedSample&) = delete;
  OwnedSample& operator=(const OwnedSample&) = delete;
  // Moving hands the sequence buffers over; the source is left zeroed.
  OwnedSample(OwnedSample&& other) noexcept : OwnedSample() { *this = std::move(other); }
  OwnedSample& operator=(OwnedSample&& other) noexcept {
    if (this != &other) {
      free_contents();
      std::memcpy(static_cast<void*>(&sample_), &other.sample_, sizeof sample_);
      std::memset(static_cast<void*>(&other.sample_), 0, sizeof sample_);
    }
    return *this;
  }

  T& get() { return sample_; }
  const T& get() const { return sample_; }
  T* operator->() { return &sample_; }
  const T* operator->() const { return &sample_; }
  T& operator*() { return sample_; }
  const T& operator*() const { return sample_; }

 private:
  void free_contents() {
    dds_sample_free(&sample_, TopicTraits<T>::descriptor(), DDS_FREE_CONTENTS);
    std::memset(static_cast<void*>(&sample_), 0, sizeof sample_);
  }
  T sample_;
};

}  // namespace pmesh
