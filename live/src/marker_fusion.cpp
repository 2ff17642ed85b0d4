#include "airground/live/marker_fusion.h"

#include <algorithm>
#include <cmath>

namespace airground::live {

const FusedMarker& MarkerFusion::add(int id, const vpTranslationVector& p) {
  Sums& s = sums_[id];
  FusedMarker& f = fused_[id];
  f.id = id;
  ++f.observations;
  s.sum = s.sum + p;
  s.sum_sq += p.sumSquare();
  const double n = static_cast<double>(f.observations);
  f.position = s.sum / n;
  // E|p − mean|² = E|p|² − |mean|²
  f.spread_m = std::sqrt(std::max(0.0, s.sum_sq / n - f.position.sumSquare()));
  return f;
}

}  // namespace airground::live
