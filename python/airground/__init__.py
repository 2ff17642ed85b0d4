"""airground: robust fiducial-marker detection, camera files, intrinsic calibration and the
DWA / GD-DWA local planners, from the airground C++ libraries.

    import cv2, airground
    image = cv2.imread("photo.jpg")                    # or airground.read_image(path)
    found = airground.detect(image, dictionary="6X6_250")
    found.ids, found.corners                           # (N,), (N, 4, 2)

Errors are ValueError (a bad argument or a malformed file) or OSError (a file that cannot be
read or written), with the one-line message `airground` prints.
"""

from ._airground import (  # noqa: F401
    Calibration,
    Camera,
    Command,
    Detections,
    __version__,
    calibrate_intrinsics,
    compute_velocity,
    dependency_versions,
    detect,
    read_camera,
    read_image,
    write_camera,
)

__all__ = [
    "Calibration",
    "Camera",
    "Command",
    "Detections",
    "calibrate_intrinsics",
    "compute_velocity",
    "detect",
    "read_camera",
    "read_image",
    "write_camera",
]
