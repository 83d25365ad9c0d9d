# The exact unified model of lens_design_320.yaml's lenses (the unified lens law: the render's
# truth.json says the same): no mirror, so gamma_v = +gamma_u.
xi: 1.1
gamma_u: 160
gamma_v: 160
u0: 159.5
v0: 159.5
