// Fuzz target: a body-pose file (`live --pose-source FILE`, docs/live.md), read and then
// looked up around its samples as the live pipeline does per frame.
#include <cstdint>

#include "airground/live/body_pose_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = airground::fuzz::writeInputFile("poses.csv", data, size);
  auto file = airground::live::BodyPoseFile::read(path, 0.05);
  airground::fuzz::expectOkOrOneLineError(file, "body pose file");
  if (!file) return 0;
  for (double t : {-1e9, 0.0, 0.005, 0.5, 1.0, 1e9}) file->poseAt(t);
  return 0;
}
