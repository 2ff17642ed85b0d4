format: airground-pose-pairs
version: 1
pairs:
  - name: a
    ITB: {matrix: [1, 0, 0, 0.5,  0, 1, 0, 0.3,  0, 0, 1, 1.2]}
    CTO: {matrix: [1, 0, 0, 0.0,  0, -1, 0, 0.1,  0, 0, -1, 1.1]}
  - ITB: {translation_m: [0.51, 0.33, 1.22], quaternion_wxyz: [0.98, 0.10, -0.14, 0.10]}
    CTO: {translation_m: [0.01, -0.02, 1.15], quaternion_wxyz: [0.02, 0.98, 0.14, 0.14]}
  - ITB: {translation_m: [0.2, 0.1, 1.0], quaternion_wxyz: [1, 0, 0, 0]}
    CTO: {translation_m: [0.0, 0.0, 1.0], quaternion_wxyz: [0, 1, 0, 0]}
