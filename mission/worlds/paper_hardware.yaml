# The reference experiment (paper section IV) on the paper's hardware as well as the twin
# can tell: the world of default.yaml with every real-world error source of docs/mission.md
# at a value typical of an AR.Drone 2.0 (its 320x240 bottom camera at 15 fps, streamed over
# Wi-Fi), an OptiTrack motion capture (~1 mm) and markers printed on an office printer.
# Each value is a typical one, not a measurement of the paper's own setup (which the paper
# does not give): the point is which source dominates, `airground bench error-budget`.
# Format: docs/mission.md.
version: 1
seed: 2026
marker_dictionary: DICT_4X4_50

area:
  type: rectangle
  min: [0.0, 0.0]
  max: [4.0, 3.0]

# Positions drawn once with Python's random.Random(2026), uniform in [0.5, 3.5] x [0.4, 2.6].
markers:
  - {id: 39, position: [0.86, 1.51], yaw: 0.07, size: 0.10, margin: 0.025}
  - {id: 5, position: [3.08, 0.63], yaw: -1.74, size: 0.10, margin: 0.025, strokes: 2}
  - {id: 7, position: [2.30, 1.62], yaw: 1.78, size: 0.10, margin: 0.025}
  - {id: 18, position: [2.14, 2.01], yaw: 1.68, size: 0.10, margin: 0.025, strokes: 3}
  - {id: 6, position: [2.75, 1.69], yaw: -1.63, size: 0.10, margin: 0.025}

obstacles:
  - {shape: box, center: [1.5, 0.9], size: [0.15, 0.9], yaw: 0.0, height: 0.4}
  - {shape: circle, center: [1.5, 2.3], radius: 0.15, height: 0.4}
  - {shape: polygon, vertices: [[2.4, 0.5], [2.7, 0.4], [2.6, 0.9]], height: 0.3}

uav:
  name: uav
  start: [0.3, 2.6, 0.0, 0.0]     # x, y, z, yaw
  mass: 0.42                      # kg, AR.Drone 2.0 with indoor hull
  inertia: [2.2e-3, 2.9e-3, 5.3e-3]
  max_thrust: 8.0
  radius: 0.25
  coverage_altitude: 1.0          # m: a = f·d/z = 320·0.10/1.0 = 32 px per marker side
  coverage_speed: 0.3
  lane_spacing: 0.5               # the image footprint at 1 m is 1.0 m x 0.75 m

ugvs:
  - {name: ugv0, start: [0.3, 0.4, 0.0], radius: 0.105, max_linear_speed: 0.22, max_angular_speed: 2.84}
  - {name: ugv1, start: [0.3, 0.9, 0.0], radius: 0.105, max_linear_speed: 0.22, max_angular_speed: 2.84}

camera:
  width: 320
  height: 240
  intrinsics: {px: 320.0, py: 320.0, u0: 159.5, v0: 119.5}   # ~64° diagonal field of view
  distortion: {kud: 0.0, kdu: 0.0}
  # BTC: 5 cm below the body centre, looking straight down, image top towards the front.
  extrinsics: {translation: [0.0, 0.0, -0.05], rpy: [3.141592653589793, 0.0, -1.5707963267948966]}
  frame_rate: 15.0
  exposure: 0.004

# OptiTrack: ~1 mm and ~0.1° per axis at 100 Hz in a small room.
motion_capture: {rate: 100.0, position_noise: 0.001, orientation_noise: 0.002}
lidar: {rays: 360, range_min: 0.12, range_max: 3.5, rate: 10.0, range_noise: 0.01}
mission: {reach_radius: 0.15, time_limit: 600.0, dynamics_rate: 500.0, planner_rate: 10.0}

error_sources:
  # The AR.Drone's bottom camera calibrated from a few chessboard views at 320x240: ~2% on
  # the focal lengths and a few pixels on the principal point (the paper blames "mainly
  # the estimation of the camera's intrinsic parameters").
  intrinsics: {focal: 0.02, principal_point: 3}
  # BTC measured by hand on the hull: a degree of tilt and a few millimetres.
  extrinsics: {rotation_deg: 1.0, translation: 0.005}
  # The video reaches the ground station over Wi-Fi ~100 ms after the exposure, varying by
  # ~10 ms, while the motion capture's poses are stamped on arrival.
  time_offset: 0.1
  time_jitter: 0.01
  # A small CMOS sensor indoors, and the drone's compressed stream (H.264; JPEG stands for it).
  image_noise: 4
  jpeg_quality: 70
  # An office printer's "fit to page": markers 1% larger than the 10 cm believed.
  print_scale: 0.01
  # Daylight from one side of the room (20% brighter across the image) and the small
  # lens's vignetting (corners 25% darker).
  lighting: {gradient: 0.2, vignetting: 0.25}
  # Auto exposure indoors: ~15 ms, a few pixels of blur at the 0.3 m/s coverage speed.
  exposure: 0.015
  # The bottom camera's CMOS sensor (QVGA at up to 60 fps) reads its rows in about one
  # frame period at that rate, 1/60 s: at 0.3 m/s and 1 m, 1.5 px of shear top to bottom.
  rolling_shutter: 0.016
  # Prints laid on the lab floor curl: a 15 cm sheet with one edge ~5 mm off the floor is
  # tilted by atan(5/150), about 2 degrees.
  marker_tilt: 2
