version: 1                      # required; this format
seed: 2026                      # required; seeds every random draw of the 
nrumarker_dictionary: DICT_4X4_50  # any DICT_<n>X<n>_<50|100|250|1000> or DICT_ARUCO_ORIGINAL
version: 1                      # required; this format
seed: 2026                      # required; seeds every random de run
marker_dictionary: DICT_4X4_50  # any DICT_<n>X<n>_<50|100|250|1000> or
area:        DICT_ARUCO_ORIGINAL

            are 