image_width: 512
image_height: 512
views: &v
  - {image: a.png, corners: *v}
