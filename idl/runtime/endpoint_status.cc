#include "idl/runtime/endpoint_status.h"

namespace pmesh::internal {

ReaderStatus cyclone_reader_status(dds_entity_t reader) {
  ReaderStatus s;
  dds_subscription_matched_status_t matched{};
  if (dds_get_subscription_matched_status(reader, &matched) == DDS_RETCODE_OK)
    s.matched_writers = matched.current_count;
  dds_sample_lost_status_t lost{};
  if (dds_get_sample_lost_status(reader, &lost) == DDS_RETCODE_OK)
    s.samples_lost = lost.total_count;
  dds_sample_rejected_status_t rejected{};
  if (dds_get_sample_rejected_status(reader, &rejected) == DDS_RETCODE_OK)
    s.samples_rejected = rejected.total_count;
  dds_requested_deadline_missed_status_t deadline{};
  if (dds_get_requested_deadline_missed_status(reader, &deadline) == DDS_RETCODE_OK)
    s.deadline_missed = deadline.total_count;
  dds_requested_incompatible_qos_status_t incompatible{};
  if (dds_get_requested_incompatible_qos_status(reader, &incompatible) == DDS_RETCODE_OK) {
    s.incompatible_qos = incompatible.total_count;
  }
  return s;
}

WriterStatus cyclone_writer_status(dds_entity_t writer) {
  WriterStatus s;
  dds_publication_matched_status_t matched{};
  if (dds_get_publication_matched_status(writer, &matched) == DDS_RETCODE_OK)
    s.matched_readers = matched.current_count;
  dds_offered_deadline_missed_status_t deadline{};
  if (dds_get_offered_deadline_missed_status(writer, &deadline) == DDS_RETCODE_OK)
    s.deadline_missed = deadline.total_count;
  dds_offered_incompatible_qos_status_t incompatible{};
  if (dds_get_offered_incompatible_qos_status(writer, &incompatible) == DDS_RETCODE_OK) {
    s.incompatible_qos = incompatible.total_count;
  }
  return s;
}

}  // namespace pmesh::internal
