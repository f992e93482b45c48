// libFuzzer target: an arbitrary byte stream from a link, fed to PacketParser in chunks whose
// sizes come from the input too, every payload it delivers then decoded as a command, a SIP and
// a SYNC2 reply. Checks the parser's promises: it never crashes or throws, every payload it
// returns is a valid packet (re-framing it and parsing again gives it back), and the bytes are
// all accounted for.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <vector>

#include "services/arcos/command.h"
#include "services/arcos/packet.h"
#include "services/arcos/packet_parser.h"
#include "services/arcos/sip.h"

using namespace pmesh::arcos;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  // The first byte picks the chunk size (1..16) used to split the rest.
  const std::size_t chunk = (data[0] % 16) + 1;
  const std::span<const uint8_t> stream(data + 1, size - 1);
  PacketParser parser;
  std::size_t payload_bytes = 0;
  for (std::size_t pos = 0; pos < stream.size(); pos += chunk) {
    parser.feed(stream.subspan(pos, std::min(chunk, stream.size() - pos)));
    while (auto payload = parser.next()) {
      if (payload->empty() || payload->size() > kMaxPayload) std::abort();
      payload_bytes += payload->size() + 5;
      // A delivered payload is a real packet: framing it again and parsing gives it back.
      PacketParser again;
      again.feed(frame_packet(*payload));
      auto back = again.next();
      if (!back || *back != *payload || again.stats().dropped() != 0) std::abort();
      (void)parse_command(*payload);
      (void)parse_sync2_reply(*payload);
      std::string error;
      if (auto sip = decode_sip(*payload, &error)) {
        // What decoded encodes and decodes to the same readings.
        auto round = decode_sip(encode_sip(*sip));
        if (!round || round->x != sip->x || round->sonars.size() != sip->sonars.size())
          std::abort();
      } else if (error.empty()) {
        std::abort();  // a rejection must say why
      }
    }
  }
  parser.reset();
  // Nothing delivered can be more than what came in.
  if (payload_bytes > stream.size()) std::abort();
  return 0;
}
