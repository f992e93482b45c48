// LoanedSamples<T>: samples taken from a reader, lent by Cyclone without copying and returned
// when this object dies. Iterate it for (data, info) pairs; samples that only announce a
// disposed or unregistered instance have no valid data and are skipped by the iterator. A take
// that Cyclone refuses (a deleted reader, a bad handle) throws DdsError: "nothing to take" and
// "could not take" must never look alike.
#pragma once

#include <dds/dds.h>

#include <array>
#include <cstddef>
#include <utility>

#include "idl/runtime/dds_error.h"

namespace pmesh {

template <typename T>
class LoanedSamples {
 public:
  static constexpr std::size_t kMaxSamples = 64;

  struct Sample {
    const T& data;
    const dds_sample_info_t& info;
  };

  LoanedSamples() = default;
  // Takes up to kMaxSamples from `reader` without waiting; throws DdsError when the take fails.
  explicit LoanedSamples(dds_entity_t reader) : reader_(reader) {
    buffers_.fill(nullptr);
    const dds_return_t n =
        check_dds(dds_take(reader, buffers_.data(), infos_.data(), kMaxSamples, kMaxSamples),
                  "taking samples");
    count_ = static_cast<std::size_t>(n);
  }
  ~LoanedSamples() { release(); }
  LoanedSamples(const LoanedSamples&) = delete;
  LoanedSamples& operator=(const LoanedSamples&) = delete;
  LoanedSamples(LoanedSamples&& other) noexcept { *this = std::move(other); }
  LoanedSamples& operator=(LoanedSamples&& other) noexcept {
    if (this != &other) {
      release();
      reader_ = other.reader_;
      buffers_ = other.buffers_;
      infos_ = other.infos_;
      count_ = std::exchange(other.count_, 0);
    }
    return *this;
  }

  // All taken samples, valid or not.
  std::size_t size() const { return count_; }
  bool empty() const { return count_ == 0; }
  const T& data(std::size_t i) const { return *static_cast<const T*>(buffers_[i]); }
  const dds_sample_info_t& info(std::size_t i) const { return infos_[i]; }

  class Iterator {
   public:
    Iterator(const LoanedSamples* owner, std::size_t i) : owner_(owner), i_(i) { skip_invalid(); }
    Sample operator*() const { return {owner_->data(i_), owner_->info(i_)}; }
    Iterator& operator++() {
      ++i_;
      skip_invalid();
      return *this;
    }
    bool operator!=(const Iterator& other) const { return i_ != other.i_; }

   private:
    void skip_invalid() {
      while (i_ < owner_->count_ && !owner_->infos_[i_].valid_data)
        ++i_;
    }
    const LoanedSamples* owner_;
    std::size_t i_;
  };
  Iterator begin() const { return Iterator(this, 0); }
  Iterator end() const { return Iterator(this, count_); }

 private:
  void release() {
    if (count_ > 0) dds_return_loan(reader_, buffers_.data(), static_cast<int32_t>(count_));
    count_ = 0;
  }

  dds_entity_t reader_ = 0;
  std::array<void*, kMaxSamples> buffers_{};
  std::array<dds_sample_info_t, kMaxSamples> infos_{};
  std::size_t count_ = 0;
};

}  // namespace pmesh
