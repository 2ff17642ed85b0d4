#include "generate_command.h"

#include <cstdio>

#include <visp3/core/vpXmlParserCamera.h>

#include "airground/datasets/dataset_format.h"
#include "airground/datasets/scene_renderer.h"
#include "airground/datasets/synthetic_frames.h"
#include "progress_bar.h"

namespace airground::datasets {
namespace {

int fail(const std::string& message) {
  std::fprintf(stderr, "airground dataset generate: %s\n", message.c_str());
  return 1;
}

/// Reads a ViSP camera XML (the first camera in it), with its distortion if it has one.
Result<DatasetCamera> readCamera(const std::string& path) {
  vpXmlParserCamera parser;
  DatasetCamera c;
  for (auto model : {vpCameraParameters::perspectiveProjWithDistortion,
                     vpCameraParameters::perspectiveProjWithoutDistortion}) {
    vpCameraParameters cam;
    if (parser.parse(cam, path, "", model) == vpXmlParserCamera::SEQUENCE_OK) {
      c.intrinsics = cam;
      c.width = parser.getWidth();
      c.height = parser.getHeight();
      if (c.width == 0 || c.height == 0)
        return makeError(path + ": camera has no image_width/image_height");
      return c;
    }
  }
  return makeError(path + ": not a readable ViSP camera XML file");
}

}  // namespace

int runGenerate(const GenerateOptions& o) {
  auto preset = parsePreset(o.preset);
  if (!preset) return fail("--preset: " + preset.error().message);
  PresetParams params = presetParams(*preset);
  if (!o.dictionary.empty()) params.dictionary = o.dictionary;
  if (o.marker_side_m > 0.0) params.marker_side_m = o.marker_side_m;
  auto generator = [&]() -> Result<SyntheticFrameGenerator> {
    if (o.camera_file.empty()) return SyntheticFrameGenerator::create(params, o.seed);
    auto cam = readCamera(o.camera_file);
    if (!cam) return cam.error();
    return SyntheticFrameGenerator::create(params, o.seed, cam->intrinsics, cam->width, cam->height);
  }();
  if (!generator) return fail(generator.error().message);

  DatasetInfo info;
  info.camera = DatasetCamera{generator->camera(), generator->params().width, generator->params().height};
  info.dictionary = params.dictionary;
  info.marker_side_m = params.marker_side_m;
  info.made_by = {{"tool", "airground dataset generate"},
                  {"preset", o.preset},
                  {"seed", std::to_string(o.seed)},
                  {"frames", std::to_string(o.frames)},
                  {"camera", o.camera_file.empty() ? "preset" : o.camera_file},
                  {"renderer", "airground SceneRenderer (mip-mapped floor texture, "
                               "supersampling " + std::to_string(params.supersampling) + ")"}};
  auto writer = DatasetWriter::create(o.out, info);
  if (!writer) return fail(writer.error().message);

  ProgressBar bar("generate " + o.preset, o.frames, o.progress);
  for (std::size_t k = 0; k < o.frames; ++k) {
    const SyntheticFrame f = generator->frame(k);
    const RenderedFrame r = f.render();
    auto added = writer->add(r.image, r.truth);
    if (!added) {
      bar.finish();
      writer->finish();
      return fail(added.error().message);
    }
    bar.update(k + 1);
  }
  bar.finish();
  auto done = writer->finish();
  if (!done) return fail(done.error().message);
  std::fprintf(stderr, "wrote %zu frames to %s\n", writer->frames(), o.out.c_str());
  return 0;
}

}  // namespace airground::datasets
