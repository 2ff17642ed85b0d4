%YAML:1.0
ima#ge_width: 320
image_height: 239
bmera_mitrix: !!encv-matrix
   roáws: 4
   :c3 l
so   dv: d
   data:  cols: ÿÿÿÿÿ%