background: 0.35
lighting: &l {ambient: 1.0, self: *l}
objects:
  - {name: board, type: board, inner_cols: 9, inner_rows: 6, square: 0.04, margin: 0.04}
