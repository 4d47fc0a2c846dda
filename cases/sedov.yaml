# The 3D Sedov-Taylor blast, E = 1 in the central particles, to t = 0.05 (shock at R = 0.348).
# python3 cases/sedov.py compares the radial profiles with the similarity solution.
case: sedov
description: "3D Sedov-Taylor blast, E = 1, gamma 5/3"
gamma: 1.6666666666666667
n: 32
t_end: 0.05
output: {interval: 0.025}
scheme: rsph
# Slightly above the tubes' 0.9, which leaves a 2D lattice unstable under shear
# (docs/validation/multid.md); the shock cases need no more.
h_factor: 1.0
# At the default sample range 0.6 RSPH's internal energy turns negative behind the first shock
# into the cold gas (as in Test 5 of the tubes); 0.3 holds.
rsph: {sample_range: 0.3}
# SPH's symmetric energy form drives e < 0 next to the hot centre at step 2 (as in Test 6).
sph: {energy_form: own_pressure}
