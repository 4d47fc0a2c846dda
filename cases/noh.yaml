# The 2D Noh implosion to t = 0.6 (shock at r = 0.2, rho = 16 behind it).
# python3 cases/noh.py compares the radial density with the exact solution.
case: noh
description: "2D Noh implosion, gamma 5/3"
gamma: 1.6666666666666667
n: 128
t_end: 0.6
output: {interval: 0.2}
scheme: rsph
# Slightly above the tubes' 0.9, which leaves a 2D lattice unstable under shear
# (docs/validation/multid.md); the shock cases need no more.
h_factor: 1.0
# At the default sample range 0.6 RSPH's internal energy turns negative behind the first shock
# into the cold gas (as in Test 5 of the tubes); 0.3 holds.
rsph: {sample_range: 0.3}
