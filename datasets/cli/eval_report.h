#pragma once
// The outputs of `airground dataset eval`: the table for people, JSON for machines, and the
// report folder (CSV, a Markdown table, gnuplot plots as PNG and SVG).

#include <string>

#include <nlohmann/json.hpp>

#include "airground/core/result.h"
#include "airground/datasets/detection_evaluation.h"

namespace airground::datasets {

nlohmann::json evaluationJson(const EvaluationResult& result, const EvaluationParams& params);
std::string evaluationTable(const EvaluationResult& result, const EvaluationParams& params);
std::string evaluationMarkdown(const EvaluationResult& result, const EvaluationParams& params);

/// Writes summary.csv, markers.csv, frames.csv, report.md, report.json and the plots
/// (recall_vs_distance, corner_error, pose_error; .png and .svg, drawn by gnuplot).
Status writeEvaluationReport(const std::string& dir, const EvaluationResult& result,
                             const EvaluationParams& params);

}  // namespace airground::datasets
