#include "idl/runtime/matched_writers.h"

#include <algorithm>
#include <cstdio>

namespace pmesh {

std::vector<MatchedWriter> matched_writers(dds_entity_t reader) {
  std::vector<MatchedWriter> out;
  const dds_return_t n = dds_get_matched_publications(reader, nullptr, 0);
  if (n <= 0) return out;
  std::vector<dds_instance_handle_t> handles(static_cast<std::size_t>(n));
  const dds_return_t got = dds_get_matched_publications(reader, handles.data(), handles.size());
  if (got <= 0) return out;
  handles.resize(std::min(handles.size(), static_cast<std::size_t>(got)));
  for (const dds_instance_handle_t h : handles) {
    dds_builtintopic_endpoint_t* ep = dds_get_matched_publication_data(reader, h);
    if (ep == nullptr) continue;  // gone in between
    MatchedWriter w;
    w.handle = h;
    char hex[3];
    for (const uint8_t byte : ep->key.v) {
      std::snprintf(hex, sizeof hex, "%02x", byte);
      w.guid += hex;
    }
    int32_t strength = 0;
    if (ep->qos != nullptr && dds_qget_ownership_strength(ep->qos, &strength))
      w.strength = strength;
    dds_builtintopic_free_endpoint(ep);
    out.push_back(std::move(w));
  }
  return out;
}

}  // namespace pmesh
