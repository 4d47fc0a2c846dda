# A travelling sound wave in the periodic unit square (delta rho / rho = 1e-4, c = 1, k = 2 pi),
# five periods. python3 cases/linear_wave.py fits its decay: nu_eff = Gamma / k^2.
case: linear_wave
description: "sound wave, delta rho/rho = 1e-4, five periods"
mode: sound
amplitude: 1.0e-4
gamma: 1.6666666666666667
n: 64
t_end: 5.0
output: {interval: 0.25}
scheme: rsph
# At 0.9, the tubes' value, and at 1.0 a 2D lattice is unstable under shear with every scheme
# (a shear wave grows 1.5-1.75x by t = 2 at 0.9, 2x by t = 5 at 1.0); at 1.2 it decays
# (docs/validation/multid.md).
h_factor: 1.2
