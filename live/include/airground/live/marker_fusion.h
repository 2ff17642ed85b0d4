#pragma once
// Fuses the inertial positions ITM of one marker id observed over many frames into one
// estimate: the running mean and the spread of the observations, so a target's position
// firms up while the vehicle flies over it.

#include <cstdint>
#include <map>

#include <visp3/core/vpTranslationVector.h>

namespace airground::live {

struct FusedMarker {
  int id = -1;
  vpTranslationVector position;  ///< mean of the observed ITM positions, metres in I
  double spread_m = 0.0;         ///< RMS distance of the observations to the mean
  std::uint64_t observations = 0;
};

class MarkerFusion {
public:
  /// Adds one observation of marker `id` at `position` (ITM's translation); returns the
  /// fused estimate including it.
  const FusedMarker& add(int id, const vpTranslationVector& position);
  const std::map<int, FusedMarker>& markers() const { return fused_; }

private:
  struct Sums {
    vpTranslationVector sum;
    double sum_sq = 0.0;  ///< Σ |p|², for the spread
  };
  std::map<int, FusedMarker> fused_;
  std::map<int, Sums> sums_;
};

}  // namespace airground::live
