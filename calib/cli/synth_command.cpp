// `airground calib synth intrinsics | extrinsics`: calibration data with known truth,
// rendered through the dataset renderer (airground/calib/chessboard_scene.h).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <random>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "airground/calib/chessboard_scene.h"
#include "airground/calib/extrinsics_file.h"
#include "airground/calib/pose_pairs_file.h"
#include "airground/calib/synthetic_calibration.h"
#include "calib_cli.h"

namespace airground::calib {

namespace {

struct SynthOptions {
  std::string out_dir;
  PatternOptions pattern;       // intrinsics: the views' board
  PatternOptions pair_pattern;  // extrinsics: the target of the pose pairs
  std::uint64_t seed = 1;
  double pixel_noise = 0.0;
  double blur = 0.0;
  // intrinsics
  int views = 20;
  double corner_noise = 0.3;
  // extrinsics
  int pairs = 10;
  double translation_noise = 0.0;
  double rotation_noise_deg = 0.0;
  std::string motion = "general";
  bool images = false;
};

std::string numbered(const std::string& stem, size_t i) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%s_%02zu.png", stem.c_str(), i);
  return buffer;
}

/// A numeric option and the least value it takes.
struct NumericBound {
  const char* name;
  double value;
  double least;
};

/// "--name: must be a number of at least L (got v)" for the first option out of its range
/// (or not finite), or "" when all are in range.
std::string outOfRange(std::initializer_list<NumericBound> bounds) {
  for (const NumericBound& b : bounds) {
    if (std::isfinite(b.value) && b.value >= b.least) continue;
    std::ostringstream message;
    message << b.name << ": must be a number of at least " << b.least << " (got " << b.value << ")";
    return message.str();
  }
  return "";
}

bool prepare(const SynthOptions& o, const PatternOptions& pattern, PatternSpec& spec, render::Optics& optics) {
  const std::string bad = outOfRange({{"--pixel-noise", o.pixel_noise, 0.0}, {"--blur", o.blur, 0.0}});
  if (!bad.empty()) {
    std::cerr << "calib synth: " << bad << "\n";
    return false;
  }
  auto resolved = pattern.resolve();
  if (!resolved) {
    std::cerr << "calib synth: " << resolved.error().message << "\n";
    return false;
  }
  spec = *resolved;
  optics.noise_sigma = o.pixel_noise;
  optics.blur_sigma_px = o.blur;
  std::error_code error;
  std::filesystem::create_directories(o.out_dir, error);
  if (error) {
    std::cerr << "calib synth: --out: " << o.out_dir << ": " << error.message() << "\n";
    return false;
  }
  return true;
}

int runSynthIntrinsics(const SynthOptions& o) {
  SyntheticIntrinsicsParams params;
  const std::string bad = outOfRange({{"--views", static_cast<double>(o.views), 1.0},
                                      {"--corner-noise", o.corner_noise, 0.0}});
  if (!bad.empty()) {
    std::cerr << "calib synth: " << bad << "\n";
    return 2;
  }
  if (!prepare(o, o.pattern, params.pattern, params.optics)) return 2;
  params.views = o.views;
  params.corner_noise_px = o.corner_noise;
  std::mt19937_64 rng(o.seed);
  auto set = makeSyntheticIntrinsics(params, rng);
  if (!set) {
    std::cerr << "calib synth: " << set.error().message << "\n";
    return 1;
  }
  const std::filesystem::path dir(o.out_dir);
  for (size_t i = 0; i < set->images.size(); ++i) {
    if (!cv::imwrite((dir / numbered("view", i)).string(), set->images[i])) {
      std::cerr << "calib synth: " << (dir / numbered("view", i)).string() << ": cannot write\n";
      return 1;
    }
  }
  const std::string truth = (dir / "camera_truth.yaml").string();
  if (Status s = writeOpenCvCamera(truth, set->camera); !s) {
    std::cerr << "calib synth: " << s.error().message << "\n";
    return 1;
  }
  std::cout << "wrote " << set->images.size() << " views and " << truth << " to " << o.out_dir << "\n";
  return 0;
}

int runSynthExtrinsics(const SynthOptions& o) {
  SyntheticPosePairsParams params;
  PatternSpec spec;
  render::Optics optics;
  const std::string bad = outOfRange({{"--pairs", static_cast<double>(o.pairs), 1.0},
                                      {"--translation-noise", o.translation_noise, 0.0},
                                      {"--rotation-noise", o.rotation_noise_deg, 0.0}});
  if (!bad.empty()) {
    std::cerr << "calib synth: " << bad << "\n";
    return 2;
  }
  if (!prepare(o, o.pair_pattern, spec, optics)) return 2;
  auto motion = parseSyntheticMotion(o.motion);
  if (!motion) {
    std::cerr << "calib synth: " << motion.error().message << "\n";
    return 2;
  }
  params.pairs = o.pairs;
  params.target = spec;
  params.motion = *motion;
  params.translation_noise_m = o.translation_noise;
  params.rotation_noise_deg = o.rotation_noise_deg;
  std::mt19937_64 rng(o.seed);
  const std::vector<SyntheticPosePair> synthetic = makeSyntheticPosePairs(params, rng);
  if (static_cast<int>(synthetic.size()) < params.pairs) {
    std::cerr << "calib synth: could only place " << synthetic.size() << " of " << params.pairs << " pose pairs\n";
    return 1;
  }

  const std::filesystem::path dir(o.out_dir);
  PosePairsFile file;
  const PinholeCamera& camera = params.camera;
  std::optional<ChessboardScene> scene;
  if (o.images) {
    // The target lies on the floor of a dataset scene where the pairs put it (ITO).
    auto created = ChessboardScene::create(spec, params.iTo);
    if (!created) {
      std::cerr << "calib synth: " << created.error().message << "\n";
      return 2;
    }
    scene = std::move(*created);
    file.camera = "camera_truth.yaml";
    file.target = spec;
    if (Status s = writeOpenCvCamera((dir / file.camera).string(), camera); !s) {
      std::cerr << "calib synth: " << s.error().message << "\n";
      return 1;
    }
    std::error_code error;
    std::filesystem::create_directories(dir / "images", error);
    if (error) {
      std::cerr << "calib synth: " << (dir / "images").string() << ": " << error.message() << "\n";
      return 1;
    }
  }
  const vpCameraParameters cam = renderableCamera(camera).value();
  for (size_t i = 0; i < synthetic.size(); ++i) {
    PosePairEntry entry{"pair " + std::to_string(i), synthetic[i].iTb, synthetic[i].cTo, ""};
    if (scene) {
      // The image shows the true pose; the tool's pose estimate carries the image noise.
      entry.cTo.reset();
      entry.image = (std::filesystem::path("images") / numbered("pair", i)).string();
      render::Optics view_optics = optics;
      view_optics.seed = rng();
      if (!cv::imwrite((dir / entry.image).string(),
                       scene->render(synthetic[i].cTo_true, cam, camera.image_size, view_optics))) {
        std::cerr << "calib synth: " << (dir / entry.image).string() << ": cannot write\n";
        return 1;
      }
    }
    file.pairs.push_back(entry);
  }
  const std::string pairs_path = (dir / "pairs.yaml").string();
  const std::string truth_path = (dir / "extrinsics_truth.yaml").string();
  CameraExtrinsics truth;
  truth.bTc = params.bTc;
  if (Status s = writePosePairsFile(pairs_path, file); !s) {
    std::cerr << "calib synth: " << s.error().message << "\n";
    return 1;
  }
  if (Status s = writeExtrinsicsFile(truth_path, truth); !s) {
    std::cerr << "calib synth: " << s.error().message << "\n";
    return 1;
  }
  std::cout << "wrote " << pairs_path << " (" << synthetic.size() << " pairs) and " << truth_path << "\n";
  return 0;
}

}  // namespace

void addSynthCommand(CLI::App& calib, int& exit_code) {
  auto options = std::make_shared<SynthOptions>();
  options->pattern.spec = SyntheticIntrinsicsParams{}.pattern;
  options->pair_pattern.spec = SyntheticPosePairsParams{}.target;
  CLI::App* synth = calib.add_subcommand("synth", "Synthetic calibration data with known truth");
  synth->require_subcommand(1);

  CLI::App* intrinsics = synth->add_subcommand("intrinsics", "Rendered views of a target by the reference camera");
  CLI::App* extrinsics = synth->add_subcommand("extrinsics", "Body/target pose pairs for hand-eye calibration");
  for (CLI::App* cmd : {intrinsics, extrinsics}) {
    cmd->add_option("--out", options->out_dir, "folder to write into")->required();
    (cmd == intrinsics ? options->pattern : options->pair_pattern).addTo(*cmd, false);
    cmd->add_option("--seed", options->seed, "random seed")->capture_default_str();
    cmd->add_option("--pixel-noise", options->pixel_noise, "Gaussian intensity noise, grey levels")->capture_default_str();
    cmd->add_option("--blur", options->blur, "Gaussian blur sigma, pixels")->capture_default_str();
  }
  intrinsics->add_option("--views", options->views, "number of views")->capture_default_str();
  intrinsics->add_option("--corner-noise", options->corner_noise, "sigma per axis of each point's offset, pixels")
      ->capture_default_str();
  intrinsics->callback([options, &exit_code] {
    exit_code = runGuarded("calib synth", [&] { return runSynthIntrinsics(*options); });
  });

  extrinsics->add_option("--pairs", options->pairs, "number of pose pairs")->capture_default_str();
  extrinsics->add_option("--translation-noise", options->translation_noise, "sigma per axis on ITB and CTO, metres")
      ->capture_default_str();
  extrinsics->add_option("--rotation-noise", options->rotation_noise_deg, "sigma per axis on ITB and CTO, degrees")
      ->capture_default_str();
  extrinsics->add_option("--motion", options->motion, "general | translation | yaw")->capture_default_str();
  extrinsics->add_flag("--images", options->images, "render images of the target instead of giving CTO");
  extrinsics->callback([options, &exit_code] {
    exit_code = runGuarded("calib synth", [&] { return runSynthExtrinsics(*options); });
  });
}

}  // namespace airground::calib
