#pragma once
// The world as the renderer draws it: the textured floor over the area, the printed
// markers (code, white margin, black strokes across it as in the paper's Fig. 6), a few
// dark blobs on the floor, and the obstacles as prisms. Seeded by the world's seed.

#include "airground/core/result.h"
#include "airground/render/scene.h"
#include "airground/render/synthetic_frames.h"
#include "airground/mission/world.h"

namespace airground::mission {

struct TwinSceneParams {
  /// Floor texture resolution. A pixel sees ~3.1 mm at the 1 m coverage altitude: 2.5 mm
  /// texels keep the texture finer than the pixels while the renderer samples it at mip
  /// level 0 only (one bilinear tap per pixel instead of a blend of two levels).
  double texel_m = 0.0025;
  double floor_border = 0.6;       ///< textured floor beyond the area, m
  double blobs_per_m2 = 4.0;       ///< dark distractors on the floor
  /// Width of a marker's strokes (world field `strokes`), in modules: below a/b, the robust
  /// detector's premise; the paper preset's range.
  render::Range stroke_thickness_modules{0.3, 0.8};
};

/// Fails naming the marker whose id the dictionary does not hold.
Result<render::Scene> twinScene(const World& world, const TwinSceneParams& params = {});

}  // namespace airground::mission
