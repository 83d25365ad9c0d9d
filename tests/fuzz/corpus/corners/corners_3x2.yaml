# omni3d board corners (BoardSpec order: k = row * cols + col)
image_width: 512
image_height: 512
principal_point: [255.5, 255.5]
board: {cols: 3, rows: 2, square_m: 0.04}
views:
  - image: "view_0.png"
    corners: [[100, 200], [130, 200], [160, 200], [100, 225], [130, 225], [160, 225]]
  - image: "view_1.png"
    corners: [[105, 197], [135, 197], [165, 197], [105, 222], [135, 222], [165, 222]]
rejected:
  - {image: "c.png", reason: "no board found"}
