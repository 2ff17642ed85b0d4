#include "airground/live/body_pose_source.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include <visp3/core/vpTranslationVector.h>

#include "airground/live/body_pose_file.h"
#include "airground/perception/frames.h"
#include "airground/live/endpoint.h"
#include "airground/live/udp_body_pose_receiver.h"

namespace airground::live {

Result<TimedBodyPose> parseBodyPoseLine(const std::string& line, const std::string& where) {
  static const char* const kFields[] = {"t", "x", "y", "z", "qw", "qx", "qy", "qz"};
  std::vector<double> v;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    if (v.size() == 8) return makeError(where + ": more than 8 fields (t,x,y,z,qw,qx,qy,qz)");
    char* end = nullptr;
    const double x = std::strtod(cell.c_str(), &end);
    while (end && (*end == ' ' || *end == '\t' || *end == '\r')) ++end;
    if (end == cell.c_str() || (end && *end != '\0') || !std::isfinite(x)) {
      // The text is quoted only when printable: a NUL or CR quoted raw would break the line.
      const bool printable = std::all_of(cell.begin(), cell.end(), [](unsigned char c) { return c >= 0x20 && c < 0x7f; });
      return makeError(where + ": field '" + kFields[v.size()] + "' is not a number" +
                       (printable && cell.size() <= 64 ? ": '" + cell + "'" : std::string()));
    }
    v.push_back(x);
  }
  if (v.size() != 8) return makeError(where + ": expected 8 fields t,x,y,z,qw,qx,qy,qz, got " + std::to_string(v.size()));
  const double norm = std::sqrt(v[4] * v[4] + v[5] * v[5] + v[6] * v[6] + v[7] * v[7]);
  if (std::abs(norm - 1.0) > 1e-3)
    return makeError(where + ": quaternion (qw,qx,qy,qz) is not unit (norm " + std::to_string(norm) + ")");
  TimedBodyPose p;
  p.t_s = v[0];
  p.iTb = perception::poseOf(vpTranslationVector(v[1], v[2], v[3]),
                             perception::Quaternion{v[4] / norm, v[5] / norm, v[6] / norm, v[7] / norm});
  return p;
}

void BodyPoseCounts::add(PoseLookup where) {
  switch (where) {
    case PoseLookup::kFound: ++found; break;
    case PoseLookup::kNoPose: ++no_pose; break;
    case PoseLookup::kIntoThePast: ++into_the_past; break;
    case PoseLookup::kIntoTheFuture: ++into_the_future; break;
  }
}

std::string describe(const BodyPoseCounts& c, const std::string& source_name) {
  return "poses from '" + source_name + "': " + std::to_string(c.found) + " found (" + std::to_string(c.waited) +
         " after waiting), " + std::to_string(c.into_the_future) + " into the future, " +
         std::to_string(c.into_the_past) + " into the past, " + std::to_string(c.no_pose) + " before the first pose";
}

Result<std::unique_ptr<BodyPoseSource>> makeBodyPoseSource(const std::string& spec,
                                                           const BodyPoseParams& params) {
  if (spec.rfind("udp://", 0) == 0) {
    Result<Endpoint> e = parseEndpoint(spec, "argument --pose-source");
    if (!e) return e.error();
    auto receiver = UdpBodyPoseReceiver::listen(e->host, e->port, params);
    if (!receiver) return receiver.error();
    return std::unique_ptr<BodyPoseSource>(std::move(*receiver));
  }
  Result<BodyPoseFile> file = BodyPoseFile::read(spec, params.file_max_extrapolation_s);
  if (!file) return file.error();
  return std::unique_ptr<BodyPoseSource>(std::make_unique<BodyPoseFile>(std::move(*file)));
}

}  // namespace airground::live
