#include "dataset_commands.h"

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "eval_command.h"
#include "generate_command.h"

namespace airground::datasets {

void addDatasetsCommands(CLI::App& app, CLI::App& /*bench*/, int& exit_code) {
  CLI::App* dataset = app.add_subcommand("dataset", "Synthetic datasets and detector evaluation");
  dataset->require_subcommand(1);

  auto generate_options = std::make_shared<GenerateOptions>();
  CLI::App* generate = dataset->add_subcommand(
      "generate", "Render a synthetic dataset (images + exact ground truth) into a folder");
  generate->add_option("--out", generate_options->out, "Output folder (created)")->required();
  generate->add_option("--preset", generate_options->preset, "paper | stress | clean | oblique | strokes")
      ->capture_default_str();
  generate->add_option("--frames", generate_options->frames, "Number of frames")
      ->capture_default_str()->check(CLI::Range(1, std::numeric_limits<int>::max()));
  generate->add_option("--seed", generate_options->seed, "Seed (same seed, same dataset)")
      ->capture_default_str();
  generate->add_option("--camera", generate_options->camera_file,
                       "Camera file, ViSP XML or OpenCV YAML (default: the preset's camera)");
  generate->add_option("--dict", generate_options->dictionary,
                       "Marker dictionary (default: the preset's, 4X4_50)");
  generate->add_option("--marker-size", generate_options->marker_side_m,
                       "Marker side in metres (default: the preset's, 0.1)");
  generate->add_flag("!--no-progress", generate_options->progress, "No progress bar");
  generate->callback([generate_options, &exit_code] { exit_code = runGenerate(*generate_options); });

  auto eval_options = std::make_shared<EvalOptions>();
  CLI::App* eval = dataset->add_subcommand(
      "eval", "Run detectors on a dataset (airground, ViSP AprilTag benchmark or a folder of "
              "images) and report recall, precision, corner and pose errors, latency");
  eval->add_option("DIR", eval_options->dataset, "Dataset folder")->required();
  eval->add_option("--detector", eval_options->detectors, "Comma-separated, of robust, opencv, aruco2014, apriltag")
      ->capture_default_str();
  eval->add_option("--out", eval_options->out, "Report folder: CSV, Markdown, PNG+SVG plots");
  eval->add_flag("--json", eval_options->json, "Print JSON instead of the table");
  eval->add_option("--dict", eval_options->dictionary,
                   "Marker dictionary (default: the dataset's; needed for a folder of images)");
  eval->add_flag("--unknown-altitude", eval_options->unknown_altitude,
                 "Do not give the robust detector the expected marker side from the altitude");
  eval->add_option("--altitude-error", eval_options->altitude_error_pct,
                   "Relative error (%) on the altitude given to the robust detector: uniform in "
                   "+-PCT per frame, seeded (an altimeter's error)")
      ->capture_default_str();
  eval->add_option("--altitude-error-seed", eval_options->altitude_error_seed,
                   "Seed of --altitude-error (frame k's error depends on seed and k only)")
      ->capture_default_str();
  eval->add_flag("!--no-progress", eval_options->progress, "No progress bar");
  eval->callback([eval_options, &exit_code] { exit_code = runEval(*eval_options); });
}

}  // namespace airground::datasets
