// Counters of a reader's or writer's health, from Cyclone's communication statuses plus the
// mesh's own sequence-number accounting. The dashboard and the experiments show these.
#pragma once

#include <dds/dds.h>

#include <cstdint>

namespace pmesh {

struct ReaderStatus {
  uint32_t matched_writers = 0;   // writers currently matched
  uint64_t samples_received = 0;  // valid samples taken through this Reader
  uint64_t samples_lost = 0;  // gaps in writers' sequence numbers, plus Cyclone's own lost count
  uint64_t samples_rejected = 0;  // refused for lack of resources
  uint64_t deadline_missed = 0;   // instances that went quiet for longer than the deadline
  uint64_t incompatible_qos = 0;  // writers that could not be matched because of QoS
};

struct WriterStatus {
  uint32_t matched_readers = 0;
  uint64_t samples_written = 0;
  uint64_t deadline_missed = 0;  // instances this writer failed to update within the deadline
  uint64_t incompatible_qos = 0;
};

namespace internal {
// Cyclone's view; the Reader and Writer add their own counts.
ReaderStatus cyclone_reader_status(dds_entity_t reader);
WriterStatus cyclone_writer_status(dds_entity_t writer);
}  // namespace internal

}  // namespace pmesh
