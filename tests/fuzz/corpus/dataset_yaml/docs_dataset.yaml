format: airground-dataset
version: 1
camera:
  width: 320
  height: 240
  model: pinhole        # or visp_kud, then kud and kdu follow (ViSP's radial model)
  px: 256.0
  py: 256.0
  u0: 159.5
  v0: 119.5
markers:
  dictionary: 4X4_50    # OpenCV predefined name, an AprilTag family (APRILTAG_36h11, …),
                        # or a custom dictionary file in the dataset folder (my_dict.yml)
  side_m: 0.1           # outer side of the black square
made_by:                # free-form: how the dataset was made
  tool: airground dataset generate
  preset: paper
  seed: 1
  frames: 500
frames: 500
images: images
ground_truth: ground_truth.jsonl
