%YAML:1.0
nmarkers: 2
markersize: 4            # bits per side, border excluded
maxCorrectionBits: 1
marker_0: "1011010001011100"   # markersize² bits, row-major, 1 = white
marker_1: "0100101110100011"
