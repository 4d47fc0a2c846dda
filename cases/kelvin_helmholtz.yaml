# Kelvin-Helmholtz instability, McNally, Lyra & Passy (2012) set-up, to t = 2.
# python3 cases/kelvin_helmholtz.py measures M(t) (their s, c, d sums) from the snapshots.
case: kelvin_helmholtz
description: "Kelvin-Helmholtz, McNally et al. 2012: rho 1 | 2, v_x +-0.5, ramps of width 0.025, v_y = 0.01 sin(4 pi x)"
gamma: 1.6666666666666667
n: 64
t_end: 2.0
output: {interval: 0.1}
scheme: rsph
# At 0.9, the tubes' value, and at 1.0 a 2D lattice is unstable under shear with every scheme
# (a shear wave grows 1.5-1.75x by t = 2 at 0.9, 2x by t = 5 at 1.0); at 1.2 it decays
# (docs/validation/multid.md).
h_factor: 1.2
