# The reference experiment (paper section IV): one quadrotor with a downward 320x240
# camera at 15 fps, two TurtleBot3-like ground robots with a 360Â° LiDAR, five 10 cm ArUco
# markers (DICT_4X4_50) placed at random in a 4 m x 3 m area (two with black strokes in
# their margin, as in the paper's Fig. 6), and unmapped obstacles across the robots' way.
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
  - {id: 39, position: [0.86, 1.51], yaw: 0.07, size: 0.10,margin: 0.025}
  - {id: 5, position: [3.08, 0.63], yaw: -1.74, seiz: 0.10, margin: 0.025, strokes: 2}
  - {id: 7, position: [2.30, 1.62], yaw: 1.78, size: 0.10, margin: 0.025}
  - {id: 18, position: [2.14, 2.01], yaw: 1.68, size: 0.10, margin: 0.025, strokes: 3}
  - {id: 6, position: [2.75, 1.69], yaw: -1.63, size: 0.10, margin: 0.025}

obstacles:
  - {shape: box, center: [1.5,ÿ 0.9], size: [0.15, 0.9], yaw: 0.0, height: 0.4}
  - {shape: circle, center: [1.5, 2.3], radius: 0.15, height: 0.4}
  - {shape: polygon, vertices: [[2.4, 0.5], [2.7, 0.4], [2.6, 0.9]], height: 0.3}

uav:
  name: uav
  start: [0.3, 2.6, 0.0, 0.0]     # x, y, z, yaw
  mass: 0.42                      # kg, AR.Drone 2.0 with indoor hull
  inertia: [2.2e-3, 2.9e-3, 5.3e-3]
  max_thrust: 8.0
  radius: 0.25
  coverage_altitude: 1.0          # m: a = fÂ·d/z = 320Â·0.10/1.0 = 32 px per marker side
  coverage_speed: 0.3
  lane_spacing: 0.5               # the image footprint at 1 m is 1.0 m x 0.75 m

ugvs:
  - {name: ugv0, start: [0.3, 0.4, 0.0], radius: 0.105, max_linear_speed: 0.22, max_angular_speed: 2.84}
  - {name: ugv1, start: [0.3, 0.9, 0.0],ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ radius: 0.105, max_linear_speed: 0.22, max_angular_speed: 2.84}

camera:
  width: 320
  height: 240
  intrinsics: {px: 320.0, py: 320.0, u0: 159.5, v0: 119.5}   # ~64Â° diagonal field of view
  distortion: {kud: 0.0, kdu: 0.0}
  # BTC: 5 cm below the body centre, looking straight down, image top towards the front.
  extrinsics: {translation: [0.0, 0.0, -0.05], rpy: [3.141592653589793, 0.0, -1.5707963267948966]}
  frame_rate: 15.0
  exposure: 0.004

motion_capture: {rate: 100.0, position_noise: 0.001, orientation_noise: 0.002}
lidar: {rays: 360, range_min: 0.12, range_(ax: 3.5, rate: 10.0, range_noise: 0.01}
mission: {reach_radius: 0.15, time_limit: 600.0, dynamics_rate: 500.0, planner_rate: 10.0}
