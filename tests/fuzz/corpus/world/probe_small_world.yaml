# A small world whose mission ends within a few seconds of wall time: the bad-input probe
# runs a mission on each of its mutations. Format: docs/mission.md.
version: 1
seed: 2026
marker_dictionary: DICT_4X4_50
area:
  type: rectangle
  min: [0.0, 0.0]
  max: [1.5, 1.0]
markers:
  - {id: 39, position: [0.9, 0.5], yaw: 0.07, size: 0.10, margin: 0.025}
obstacles:
  - {shape: circle, center: [1.3, 0.2], radius: 0.05, height: 0.4}
uav:
  name: uav
  start: [0.3, 0.5, 0.0, 0.0]
  mass: 0.42
  inertia: [2.2e-3, 2.9e-3, 5.3e-3]
  max_thrust: 8.0
  radius: 0.25
  coverage_altitude: 1.0
  coverage_speed: 0.3
  lane_spacing: 0.5
ugvs:
  - {name: ugv0, start: [0.5, 0.2, 0.0], radius: 0.105, max_linear_speed: 0.22, max_angular_speed: 2.84}
camera:
  width: 320
  height: 240
  intrinsics: {px: 320.0, py: 320.0, u0: 159.5, v0: 119.5}
  distortion: {kud: 0.0, kdu: 0.0}
  extrinsics: {translation: [0.0, 0.0, -0.05], rpy: [3.141592653589793, 0.0, -1.5707963267948966]}
  frame_rate: 15.0
  exposure: 0.004
motion_capture: {rate: 100.0, position_noise: 0.001, orientation_noise: 0.002}
lidar: {rays: 360, range_min: 0.12, range_max: 3.5, rate: 10.0, range_noise: 0.01}
mission: {reach_radius: 0.15, time_limit: 120.0, dynamics_rate: 500.0, planner_rate: 10.0}
