name: alias_self
seed: 1
stages:
  - name: e
    type: echo
    params: &p {value: 1, self: *p}
    sweep: &s {key: value, values: [1, 2], again: *s}
