// Writes the demo frame of the README's main job into DIR: frame.png (a paper-preset frame
// with several 10 cm DICT_4X4_50 markers, some with strokes across their margin) and
// camera.xml (its exact camera, ViSP format, camera name "airground").

#include <cstdio>
#include <filesystem>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <visp3/core/vpImageConvert.h>
#include <visp3/core/vpXmlParserCamera.h>

#include "airground/render/synthetic_frames.h"

int main(int argc, char** argv) {
  using namespace airground;
  if (argc != 2) {
    std::fprintf(stderr, "usage: airground_demo_frame DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  render::PresetParams params = render::presetParams(render::Preset::Paper);
  params.altitude_m = {0.9, 1.1};
  params.markers_min = 3;
  params.markers_max = 4;
  auto generator = render::SyntheticFrameGenerator::create(params, 2026);
  if (!generator) {
    std::fprintf(stderr, "airground_demo_frame: %s\n", generator.error().message.c_str());
    return 1;
  }
  // The first frame with three markers in full view, with and without strokes.
  for (std::uint64_t k = 0; k < 1000; ++k) {
    const render::SyntheticFrame f = generator->frame(k);
    int full = 0, with_strokes = 0;
    for (const render::SceneMarker& m : f.scene.markers) with_strokes += !m.strokes.empty();
    if (with_strokes == 0 || with_strokes == static_cast<int>(f.scene.markers.size())) continue;
    const render::RenderedFrame r = f.render();
    for (const render::MarkerTruth& t : r.truth.markers) full += t.fully_visible;
    if (full < 3) continue;
    cv::Mat out;
    vpImageConvert::convert(r.image, out);
    if (!cv::imwrite(dir + "/frame.png", out)) {
      std::fprintf(stderr, "airground_demo_frame: cannot write %s/frame.png\n", dir.c_str());
      return 1;
    }
    // vpXmlParserCamera refuses to save a camera name the file holds already: rewrite it.
    std::error_code ec;
    std::filesystem::remove(dir + "/camera.xml", ec);
    vpXmlParserCamera xml;
    if (xml.save(f.cam, dir + "/camera.xml", "airground", f.width, f.height) !=
        vpXmlParserCamera::SEQUENCE_OK) {
      std::fprintf(stderr, "airground_demo_frame: cannot write %s/camera.xml\n", dir.c_str());
      return 1;
    }
    return 0;
  }
  std::fprintf(stderr, "airground_demo_frame: no suitable frame found\n");
  return 1;
}
