# Test 6 of Table 1 (Cao, Patra & Pitman): strong blast, pressure ratio 1e5.
case: shock_tube
description: "Table 1, Test 6: strong blast, pressure ratio 1e5"
gamma: 1.4
left:  {rho: 1.0, p: 1000.0, v: 0}
right: {rho: 1.0, p: 0.01, v: 0}
x_min: -0.5
x_max: 0.5
x_interface: 0.0
mass: 0.003
t_end: 0.01
boundary: far_field
scheme: rsph
# Standard SPH with eq. (11)'s symmetric energy equation drives the cold side of a 1e5 pressure
# jump to e < 0 in the second step; the own-pressure form conserves energy as well and stays positive.
sph.energy_form: own_pressure
# RSPH samples a narrower range here, as the paper does for Tests 4 and 6 (Figs. 9 and 11):
# measured L1(rho) with w = 0.6 / 0.3 is 0.096 / 0.051 (Test 4) and 0.151 / 0.057 (Test 6).
rsph.sample_range: 0.3
