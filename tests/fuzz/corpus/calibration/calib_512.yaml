# The exact unified model of design_512.yaml's sensor (the render's truth.json says the same; the
# test checks it): xi of the mirror, gamma_v = -gamma_u (one reflection).
xi: 0.9662890545572131
gamma_u: 173.78525282351725
gamma_v: -173.78525282351725
u0: 255.5
v0: 255.5
