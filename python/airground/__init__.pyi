# Type stubs of the airground module (python/src/airground_module.cpp).
import os
from typing import Iterator, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str
dependency_versions: str

_Path = Union[str, os.PathLike[str]]

class Camera:
    def __init__(
        self,
        px: float,
        py: float,
        u0: float,
        v0: float,
        width: int = 0,
        height: int = 0,
        kud: float = 0.0,
        kdu: float = 0.0,
        distortion: Optional[Tuple[float, float, float, float, float]] = None,
    ) -> None: ...
    @property
    def px(self) -> float: ...
    @property
    def py(self) -> float: ...
    @property
    def u0(self) -> float: ...
    @property
    def v0(self) -> float: ...
    @property
    def kud(self) -> float: ...
    @property
    def kdu(self) -> float: ...
    @property
    def width(self) -> int: ...
    @property
    def height(self) -> int: ...
    @property
    def distortion(self) -> Optional[Tuple[float, float, float, float, float]]: ...
    @property
    def model(self) -> str: ...
    @property
    def matrix(self) -> npt.NDArray[np.float64]: ...

class Detections:
    @property
    def ids(self) -> npt.NDArray[np.int32]: ...
    @property
    def corners(self) -> npt.NDArray[np.float64]: ...
    @property
    def poses(self) -> Optional[npt.NDArray[np.float64]]: ...
    @property
    def reprojection_error_px(self) -> Optional[npt.NDArray[np.float64]]: ...
    @property
    def ambiguous(self) -> npt.NDArray[np.bool_]: ...
    @property
    def bit_errors(self) -> npt.NDArray[np.int32]: ...
    def __len__(self) -> int: ...

class Calibration:
    @property
    def camera(self) -> Camera: ...
    @property
    def model(self) -> str: ...
    @property
    def rms_px(self) -> float: ...
    @property
    def parameters(self) -> dict[str, Tuple[float, float]]: ...
    @property
    def views(self) -> list[dict[str, object]]: ...
    @property
    def not_found(self) -> list[Tuple[str, str]]: ...

class Command:
    @property
    def linear(self) -> float: ...
    @property
    def angular(self) -> float: ...
    @property
    def status(self) -> str: ...
    @property
    def cost_evaluations(self) -> int: ...
    def __iter__(self) -> Iterator[float]: ...

def detect(
    image: npt.NDArray[np.uint8],
    dictionary: str = "4X4_50",
    marker_px: Optional[float] = None,
    camera: Union[Camera, _Path, None] = None,
    marker_size: Optional[float] = None,
    detector: str = "robust",
) -> Detections: ...
def read_image(path: _Path) -> npt.NDArray[np.uint8]: ...
def read_camera(path: _Path, name: str = "") -> Camera: ...
def write_camera(path: _Path, camera: Camera, name: str = "camera") -> None: ...
def calibrate_intrinsics(
    images: Sequence[Union[_Path, npt.NDArray[np.uint8]]],
    pattern: str = "chessboard",
    cols: int = 9,
    rows: int = 6,
    square: float = 0.03,
    marker: float = 0.0,
    dictionary: str = "DICT_4X4_50",
    model: str = "opencv",
    names: Optional[Sequence[str]] = None,
) -> Calibration: ...
def compute_velocity(
    scan: npt.ArrayLike,
    pose: Tuple[float, float, float],
    goal: Tuple[float, float],
    planner: str = "gd-dwa",
    velocity: Tuple[float, float] = (0.0, 0.0),
    angle_min: float = 0.0,
    angle_increment: Optional[float] = None,
    range_min: float = 0.12,
    range_max: float = 3.5,
) -> Command: ...
