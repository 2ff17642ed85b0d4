format: airground-extrinsics
version: 1
BTC:
  translation_m: [0.0, 0.0, -0.05]
  quaternion_wxyz: [0, 0.7071067811865476, -0.7071067811865476, 0]
