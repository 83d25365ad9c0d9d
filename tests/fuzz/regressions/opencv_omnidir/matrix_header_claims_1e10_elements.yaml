%YAML:1.0
---
K: !!opencv-matrix
   rows: 100000
   cols: 100000
   dt: d
   data: [1., 2.]
D: !!opencv-matrix
   rows: 1
   cols: 4
   dt: d
   data: [0., 0., 0., 0.]
xi: 1.
