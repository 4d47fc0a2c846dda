# Gresho-Chan vortex, a steady 2D state, to t = 1. python3 cases/gresho.py gives L1(v_phi)
# against the exact v_phi(r) and the kinetic-energy loss.
case: gresho
description: "Gresho-Chan vortex, rho 1, gamma 5/3"
gamma: 1.6666666666666667
n: 64
t_end: 1.0
output: {interval: 0.5}
scheme: rsph
# At 0.9, the tubes' value, and at 1.0 a 2D lattice is unstable under shear with every scheme
# (a shear wave grows 1.5-1.75x by t = 2 at 0.9, 2x by t = 5 at 1.0); at 1.2 it decays
# (docs/validation/multid.md).
h_factor: 1.2
