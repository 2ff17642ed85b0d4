#include "generate_command.h"

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "airground/datasets/dataset_format.h"
#include "airground/render/lens_distortion.h"
#include "airground/render/scene_renderer.h"
#include "airground/render/synthetic_frames.h"
#include "airground/perception/camera_file.h"
#include "airground/perception/image_file.h"
#include "progress_bar.h"

namespace airground::datasets {
namespace {

/// Largest camera image `dataset generate` renders: 16 megapixels (2^24, e.g. 4096×4096),
/// about 400 MiB of rays and buffers.
constexpr std::uint64_t kMaxRenderedPixels = std::uint64_t{1} << 24;

int fail(const std::string& message) {
  std::fprintf(stderr, "airground dataset generate: %s\n", message.c_str());
  return 1;
}

/// Reads a camera file (ViSP XML or OpenCV YAML, perception/camera_file.h) for the
/// renderer, which models ViSP's kud distortion: an OpenCV k1 maps onto it exactly, other
/// OpenCV coefficients are refused.
Result<DatasetCamera> readCamera(const std::string& path) {
  auto model = perception::readCameraFile(path);
  if (!model) return model.error();
  DatasetCamera c;
  c.intrinsics = model->intrinsics;
  c.width = model->width;
  c.height = model->height;
  if (c.width == 0 || c.height == 0) return makeError(path + ": the camera has no image size");
  // The renderer keeps a ray per pixel (16 bytes) and a float image: refused before any allocation.
  if (const Status size = perception::checkImageSize(path + ": field image_width x image_height", c.width, c.height,
                                                     kMaxRenderedPixels);
      !size)
    return size.error();
  if (model->opencv_distortion) {
    const auto& k = *model->opencv_distortion;
    if (k[1] != 0.0 || k[2] != 0.0 || k[3] != 0.0 || k[4] != 0.0)
      return makeError(path + ": distortion_coefficients: the renderer models k1 only (ViSP's kud)");
    const vpCameraParameters& i = model->intrinsics;
    // OpenCV's k1 is ViSP's kud (both distort undistorted metres); kdu is fitted to its inverse.
    if (k[0] != 0.0)
      c.intrinsics = render::cameraWithFittedKdu(i.get_px(), i.get_py(), i.get_u0(), i.get_v0(), k[0], c.width, c.height);
  }
  if (c.intrinsics.get_projModel() == vpCameraParameters::ProjWithKannalaBrandtDistortion)
    return makeError(path + ": Kannala-Brandt distortion is not modelled by the renderer");
  return c;
}

}  // namespace

int runGenerate(const GenerateOptions& o) {
  auto preset = render::parsePreset(o.preset);
  if (!preset) return fail("--preset: " + preset.error().message);
  render::PresetParams params = render::presetParams(*preset);
  if (!o.dictionary.empty()) params.dictionary = o.dictionary;
  if (o.marker_side_m) {
    if (!std::isfinite(*o.marker_side_m) || *o.marker_side_m <= 0.0)
      return fail("--marker-size: must be positive and finite (metres)");
    params.marker_side_m = *o.marker_side_m;
  }
  auto generator = [&]() -> Result<render::SyntheticFrameGenerator> {
    if (o.camera_file.empty()) return render::SyntheticFrameGenerator::create(params, o.seed);
    auto cam = readCamera(o.camera_file);
    if (!cam) return cam.error();
    return render::SyntheticFrameGenerator::create(params, o.seed, cam->intrinsics, cam->width, cam->height);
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
    const render::SyntheticFrame f = generator->frame(k);
    const render::RenderedFrame r = f.render();
    auto added = writer->add(r.image, r.truth);
    if (!added) {
      bar.finish();
      writer->abandon();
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
