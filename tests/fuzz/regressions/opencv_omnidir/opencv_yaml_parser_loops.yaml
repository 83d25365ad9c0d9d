%YAML:1.02.54
   cols: 4
 @[ -1.0et: 512
