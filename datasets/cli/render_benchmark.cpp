#include "render_benchmark.h"

#include <benchmark/benchmark.h>

#include <visp3/core/vpImagePoint.h>
#include <visp3/robot/vpImageSimulator.h>

#include "airground/datasets/scene_renderer.h"
#include "airground/datasets/synthetic_frames.h"

namespace airground::datasets {
namespace {

/// A paper-preset frame (fixed seed) and its renderer, built once per benchmark.
struct PaperFixture {
  SyntheticFrame frame;
  SceneRenderer renderer;
  explicit PaperFixture(Preset preset, int supersampling)
      : frame(SyntheticFrameGenerator::create(presetParams(preset), 7)->frame(3)),
        renderer(frame.scene, [&] {
          RenderParams p;
          p.supersampling = supersampling;
          return p;
        }()) {}
};

void renderFrames(benchmark::State& state, Preset preset, int supersampling) {
  const PaperFixture fx(preset, supersampling);
  vpImage<unsigned char> image;
  FrameTruth truth;
  for (auto _ : state) {
    fx.renderer.render(fx.frame.iTc, fx.frame.cam, fx.frame.width, fx.frame.height,
                       fx.frame.optics, image, truth);
    benchmark::DoNotOptimize(image.bitmap);
  }
  state.counters["px"] = static_cast<double>(fx.frame.width) * fx.frame.height;
}

/// The simulated UAV camera: one ray per pixel, with the paper optics (blur, noise).
void BM_RenderPaper320x240(benchmark::State& state) { renderFrames(state, Preset::Paper, 1); }
/// Dataset quality: 2×2 rays per pixel.
void BM_RenderPaper320x240Supersampled(benchmark::State& state) {
  renderFrames(state, Preset::Paper, 2);
}
/// Stress preset: distortion, shadows, occluders, motion blur (several poses per frame).
void BM_RenderStress320x240(benchmark::State& state) { renderFrames(state, Preset::Stress, 1); }

/// Baseline: ViSP's vpImageSimulator projecting one textured square (the floor's texture at
/// level 0) into the same 320×240 camera, bilinear interpolation.
void BM_VispImageSimulator320x240(benchmark::State& state) {
  const PaperFixture fx(Preset::Paper, 1);
  vpImage<unsigned char> texture(1024, 1024);
  for (unsigned r = 0; r < texture.getHeight(); ++r)
    for (unsigned c = 0; c < texture.getWidth(); ++c)
      texture[r][c] = static_cast<unsigned char>((r * 7 + c * 13) & 255);
  vpImageSimulator sim;
  sim.setInterpolationType(vpImageSimulator::BILINEAR_INTERPOLATION);
  const double half = 2.0;
  std::vector<vpPoint> corners = {vpPoint(-half, half, 0), vpPoint(half, half, 0),
                                  vpPoint(half, -half, 0), vpPoint(-half, -half, 0)};
  sim.init(texture, corners);
  const vpHomogeneousMatrix cMo = fx.frame.iTc.inverse() *
                                  vpHomogeneousMatrix(fx.frame.iTc[0][3], fx.frame.iTc[1][3], 0, 0, 0, 0);
  vpImage<unsigned char> image(fx.frame.height, fx.frame.width, 0);
  for (auto _ : state) {
    sim.setCameraPosition(cMo);
    sim.getImage(image, fx.frame.cam);
    benchmark::DoNotOptimize(image.bitmap);
  }
}

}  // namespace

int runRenderBenchmarks(const std::vector<std::string>& extra_args) {
  benchmark::RegisterBenchmark("render/paper_320x240", BM_RenderPaper320x240)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("render/paper_320x240_supersampled", BM_RenderPaper320x240Supersampled)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("render/stress_320x240", BM_RenderStress320x240)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("baseline/visp_image_simulator_320x240", BM_VispImageSimulator320x240)
      ->Unit(benchmark::kMillisecond);
  std::vector<std::string> args{"airground bench render"};
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  int argc = static_cast<int>(argv.size());
  benchmark::Initialize(&argc, argv.data());
  if (benchmark::ReportUnrecognizedArguments(argc, argv.data())) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace airground::datasets
