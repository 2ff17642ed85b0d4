format: airground-pose-pairs
version: 1
camera: camera.xml            # needed when a pair has an image; relative to this file
target:                       # needed when a pair has an image
  pattern: chessboard         # chessboard | circles | charuco
  cols: 9
  rows: 6
  square: 0.05                # metres
  # marker: 0.035             # charuco only
  # dict: DICT_4X4_50         # charuco only
pairs:
  - name: p0                  # optional; default "pair N"
    ITB: {translation_m: [0.51, 0.33, 1.22], quaternion_wxyz: [0.98, 0.10, -0.14, 0.10]}
    CTO: {translation_m: [0.01, -0.02, 1.15], quaternion_wxyz: [0.02, 0.98, 0.14, 0.14]}
  - name: p1
    ITB: {matrix: [1, 0, 0, 0.5,  0, 1, 0, 0.3,  0, 0, 1, 1.2]}
    image: images/p1.png      # instead of CTO
