// Fuzz target: one UDP datagram of a motion-capture bridge (`live --pose-source udp://...`),
// handled as UdpBodyPoseReceiver handles it (split into lines, comments and the header
// skipped, each line parsed and buffered), then the buffer looked up at a few stamps. The
// socket itself is left out: the datagram's bytes are the whole input.
#include <cstdint>
#include <sstream>
#include <string>

#include "airground/live/body_pose_buffer.h"
#include "airground/live/body_pose_source.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  airground::live::BodyPoseBuffer buffer(8);
  std::stringstream lines(std::string(reinterpret_cast<const char*>(data), size));
  std::string line;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("t,", 0) == 0) continue;
    auto pose = airground::live::parseBodyPoseLine(line, "udp://127.0.0.1:5601");
    airground::fuzz::expectOkOrOneLineError(pose, "udp pose line");
    if (pose) buffer.insert(std::move(*pose));
  }
  if (const auto newest = buffer.newestStamp())
    for (double dt : {-1.0, -0.01, 0.0, 0.01}) buffer.at(*newest + dt);
  return 0;
}
