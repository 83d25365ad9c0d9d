<?xml version="1.0"?>
<opencv_storage>
<K type_id="opencv-matrix">
  <rows>3</rows>
  <cols>3</cols>
  <dt>d</dt>
  <data>
    274.2 0. 511.5 0. 274.2 511.5 0. 0. 1.</data></K>
<D type_id="opencv-matrix">
  <rows>1</rows>
  <cols>4</cols>
  <dt>f</dt>
  <data>
    0. 0. 0. 0.</data></D>
<xi>0.9661</xi>
<image_width>1024</image_width>
<image_height>1024</image_height>
</opencv_storage>
