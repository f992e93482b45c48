// Non-blocking descriptor reads and writes shared by the TCP and serial links.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace pmesh::sip_bridge::internal {

// read() without blocking: bytes read, 0 when nothing is there, -1 on error or, when
// `zero_is_eof` (sockets; a raw tty returns 0 for "nothing yet"), end of stream.
long read_available(int fd, std::span<uint8_t> buffer, bool zero_is_eof, const std::string& what,
                    std::string& error);

// Writes everything, polling for writability up to `timeout_ms` in total; false on error. On a
// socket it uses send(MSG_NOSIGNAL), so a peer that went away is an error, not a SIGPIPE.
bool write_fully(int fd, std::span<const uint8_t> bytes, int timeout_ms, bool is_socket,
                 const std::string& what, std::string& error);

}  // namespace pmesh::sip_bridge::internal
