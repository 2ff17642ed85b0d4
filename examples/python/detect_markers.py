#!/usr/bin/env python3
"""Detects fiducial markers in an image and prints their ids, corners and, with a camera
file and the marker size, their poses (the same lines as examples/cpp/detect_markers).

    python3 detect_markers.py IMAGE [--dict 4X4_50] [--camera camera.xml --marker-size 0.1]

With OpenCV's Python module, `cv2.imread(path)` (BGR) works as well as airground.read_image.
"""

import argparse
import sys

import airground


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("image")
    parser.add_argument("--dict", default="4X4_50")
    parser.add_argument("--camera")
    parser.add_argument("--marker-size", type=float)
    args = parser.parse_args()
    try:
        image = airground.read_image(args.image)  # H x W uint8, as `airground detect` reads it
        camera = airground.read_camera(args.camera) if args.camera else None
        found = airground.detect(image, dictionary=args.dict, camera=camera,
                                 marker_size=args.marker_size)
    except (ValueError, OSError) as error:
        print(error, file=sys.stderr)
        return 2
    print(f"{len(found)} markers")
    for k, marker_id in enumerate(found.ids):
        corners = " ".join(f"{u:.7f} {v:.7f}" for u, v in found.corners[k])
        print(f"marker {marker_id} corners {corners}")
        if found.poses is not None and not (found.poses[k] != found.poses[k]).any():
            pose = found.poses[k]  # 4 x 4, the marker's pose in the camera frame
            t = " ".join(f"{x:.7f}" for x in pose[:3, 3])
            rotation = " ".join(f"{x:.7f}" for x in pose[:3, :3].ravel())
            print(f"marker {marker_id} pose t {t} R {rotation} "
                  f"reprojection_error_px {found.reprojection_error_px[k]:.7f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
