%YAML:1.0
---
K: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1.7378525282351725e+02, 0., 2.555e+02, 0.,
       1.7378525282351725e+02, 2.555e+02, 0., 0., 1. ]
D: !!opencv-matrix
   rows: 1
   cols: 4
   dt: d
   data: [ -1.0e-02, 2.0e-03, 1.0e-04, -2.0e-04 ]
xi: 9.6628905455721310e-01
image_width: 512
image_height: 512
