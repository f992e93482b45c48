// The TCP pieces the mesh needs: a non-blocking listener (the simulator's ARCOS server), accepting
// a client, and connecting with a time limit (the bridge's link). IPv4 only, like ARCOS clients.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "idl/posix/unique_fd.h"

namespace pmesh::posix {

// Binds and listens (SO_REUSEADDR, non-blocking); throws std::runtime_error naming the address.
UniqueFd open_listener(const std::string& address, uint16_t port, const std::string& what);
// The port a bound socket has (the one the kernel chose for port 0), 0 when unknown.
uint16_t bound_port(int fd);
// A pending connection, non-blocking, TCP_NODELAY; an invalid fd when there is none.
UniqueFd accept_client(int listener);
// "127.0.0.1:50123" for a connected IPv4 socket, "?" when unknown.
std::string peer_name(int fd);

// Connects to host:port within `timeout`; the socket is non-blocking and TCP_NODELAY (commands
// are a few bytes each, Nagle would hold them back). On failure an invalid fd and `error` says
// why, starting with `what`.
UniqueFd connect_tcp(const std::string& host, uint16_t port, std::chrono::milliseconds timeout,
                     const std::string& what, std::string& error);

}  // namespace pmesh::posix
