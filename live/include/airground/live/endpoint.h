#pragma once
// Network endpoints given on the command line: tcp://HOST:PORT and udp://HOST:PORT, and
// their resolution to a socket address (IPv4 or IPv6, POSIX getaddrinfo).

#include <sys/socket.h>

#include <string>

#include "airground/core/result.h"

namespace airground::live {

struct Endpoint {
  enum class Protocol { kTcp, kUdp };
  Protocol protocol = Protocol::kTcp;
  std::string host;
  int port = 0;

  std::string url() const;
};

/// Parses "tcp://HOST:PORT" or "udp://HOST:PORT" ([v6addr] in brackets); `argument`
/// names the option in the error ("argument --publish: ...").
Result<Endpoint> parseEndpoint(const std::string& url, const std::string& argument);

struct SocketAddress {
  sockaddr_storage storage{};
  socklen_t length = 0;
  int family = 0;
};

/// Resolves the endpoint's host (numeric or a name); passive for an address to bind.
Result<SocketAddress> resolve(const Endpoint& endpoint, bool passive);

}  // namespace airground::live
