version: 1                      # required; this format
seed: 2026                      # required; seeds every random draw of the run
marker_dictionary: DICT_4X4_50  # any DICT_<n>X<n>_<50|100|250|1000> or DICT_ARUCO_ORIGINAL

area:                           # required: the search area
  type: rectangle               # rectangle (min, max) or polygon (vertices: [[x, y], ...])
  min: [0.0, 0.0]
  max: [4.0, 3.0]

markers:                        # required, at least one
  - id: 39                      # required, unique, in the dictionary
    position: [0.86, 1.51]      # required, centre on the floor
    yaw: 0.07                   # 0
    size: 0.10                  # required, side of the black square (m)
    margin: 0.025               # size/4: white margin around it (m)
    strokes: 2                  # 0: black strokes across the margin (paper Fig. 6)

obstacles:                      # optional: unmapped obstacles, none in any map
  - {shape: circle, center: [1.5, 2.3], radius: 0.15, height: 0.4}
  - {shape: box, center: [1.5, 0.9], size: [0.15, 0.9], yaw: 0.0}
  - {shape: polygon, vertices: [[2.4, 0.5], [2.7, 0.4], [2.6, 0.9]]}   # height: 0.3

uav:                            # required
  name: uav
  start: [0.3, 2.6, 0.0, 0.0]   # required: x, y, z, yaw
  mass: 0.42                    # kg
  inertia: [2.2e-3, 2.9e-3, 5.3e-3]   # kg·m², diagonal
  max_thrust: 8.0               # N, must exceed mass·g
  radius: 0.25                  # footprint for start-pose checks (m)
  coverage_altitude: 1.0        # m
  coverage_speed: 0.3           # m/s
  lane_spacing: 0.5             # m; at most the footprint across the lanes minus a marker with its margin at 45° and 3 px each side

ugvs:                           # required, at least one
  - name: ugv0                  # required, unique
    start: [0.3, 0.4, 0.0]      # required: x, y, yaw
    radius: 0.105               # m (TurtleBot3 Burger)
    max_linear_speed: 0.22      # m/s
    max_angular_speed: 2.84     # rad/s
    max_linear_accel: 1.0       # m/s²
    max_angular_accel: 4.0      # rad/s²

camera:                         # required
  width: 320                    # required
  height: 240                   # required
  intrinsics: {px: 320.0, py: 320.0, u0: 159.5, v0: 119.5}   # required (ViSP naming, pixels)
  distortion: {kud: 0.0, kdu: 0.0}                           # ViSP radial model; without kdu, the least-squares inverse of kud
  extrinsics:                   # BTC; default: looking straight down, image top forwards
    translation: [0.0, 0.0, -0.05]
    rpy: [3.141592653589793, 0.0, -1.5707963267948966]       # R = Rz(yaw)·Ry(pitch)·Rx(roll)
  frame_rate: 15.0              # required, Hz
  exposure: 0.004               # s

calibration:                    # optional: what the UAV believes (below); paths relative to this file
  camera: calib/camera.xml      # ViSP camera XML or OpenCV YAML, as `airground calib intrinsics` writes
  extrinsics: calib/extrinsics.yaml   # BTC, as `airground calib extrinsics` writes

motion_capture: {rate: 100.0, position_noise: 0.001, orientation_noise: 0.002}   # Hz, m, rad (std)
lidar: {rays: 360, range_min: 0.12, range_max: 3.5, rate: 10.0, range_noise: 0.01}
mission: {reach_radius: 0.15, time_limit: 600.0, dynamics_rate: 500.0, planner_rate: 10.0}
