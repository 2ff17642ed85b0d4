#include "airground/live/endpoint.h"

#include <netdb.h>

#include <cstring>

namespace airground::live {

std::string Endpoint::url() const {
  const bool v6 = host.find(':') != std::string::npos;
  return std::string(protocol == Protocol::kTcp ? "tcp://" : "udp://") + (v6 ? "[" + host + "]" : host) +
         ":" + std::to_string(port);
}

Result<Endpoint> parseEndpoint(const std::string& url, const std::string& argument) {
  const std::string what = argument + ": '" + url + "'";
  Endpoint e;
  std::string rest;
  if (url.rfind("tcp://", 0) == 0) {
    e.protocol = Endpoint::Protocol::kTcp;
  } else if (url.rfind("udp://", 0) == 0) {
    e.protocol = Endpoint::Protocol::kUdp;
  } else {
    return makeError(what + " must start with tcp:// or udp://");
  }
  rest = url.substr(6);
  std::string port;
  if (!rest.empty() && rest.front() == '[') {
    const auto close = rest.find(']');
    if (close == std::string::npos || close + 1 >= rest.size() || rest[close + 1] != ':')
      return makeError(what + " needs [ADDRESS]:PORT");
    e.host = rest.substr(1, close - 1);
    port = rest.substr(close + 2);
  } else {
    const auto colon = rest.rfind(':');
    if (colon == std::string::npos) return makeError(what + " needs HOST:PORT");
    e.host = rest.substr(0, colon);
    port = rest.substr(colon + 1);
  }
  if (e.host.empty()) return makeError(what + " has no host");
  if (port.empty() || port.find_first_not_of("0123456789") != std::string::npos || port.size() > 5)
    return makeError(what + " has no valid port");
  e.port = std::stoi(port);
  if (e.port > 65535) return makeError(what + " port is above 65535");
  return e;
}

Result<SocketAddress> resolve(const Endpoint& endpoint, bool passive) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = endpoint.protocol == Endpoint::Protocol::kTcp ? SOCK_STREAM : SOCK_DGRAM;
  if (passive) hints.ai_flags = AI_PASSIVE;
  addrinfo* found = nullptr;
  const std::string port = std::to_string(endpoint.port);
  const int rc = ::getaddrinfo(endpoint.host.c_str(), port.c_str(), &hints, &found);
  if (rc != 0 || found == nullptr)
    return makeError(endpoint.url() + ": cannot resolve host: " + ::gai_strerror(rc));
  SocketAddress a;
  std::memcpy(&a.storage, found->ai_addr, found->ai_addrlen);
  a.length = static_cast<socklen_t>(found->ai_addrlen);
  a.family = found->ai_family;
  ::freeaddrinfo(found);
  return a;
}

}  // namespace airground::live
