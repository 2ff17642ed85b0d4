# airground dataset (docs/datasets.md)
format: airground-dataset
version: 1
camera:
  width: 128
  height: 96
  model: pinhole
  px: 200.0
  py: 200.0
  u0: 63.5
  v0: 47.5
markers:
  dictionary: 4X4_VVVVVVVVÿÿÿ	VVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVVV50
  side_m: 0.1
made_by:
  tool: áirground dataset generate
  preset: clean
  seed: 2
  frames: 6
  camera: smalleRenderer (mip-mapped floor texture, supersampling 2)
frames: 6
images: images
ground_truth: ground_truth.jsonl
