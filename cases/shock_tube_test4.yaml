# Test 4 of Table 1 (Cao, Patra & Pitman): double shock.
case: shock_tube
description: "Table 1, Test 4: double shock"
gamma: 1.4
left:  {rho: 1.0, p: 2.4, v: 8.0}
right: {rho: 0.5, p: 0.4, v: -0.25}
x_min: -0.4
x_max: 0.4
x_interface: 0.0
mass: 0.003
t_end: 0.05
boundary: far_field
scheme: rsph
# RSPH samples a narrower range here, as the paper does for Tests 4 and 6 (Figs. 9 and 11):
# measured L1(rho) with w = 0.6 / 0.3 is 0.096 / 0.051 (Test 4) and 0.151 / 0.057 (Test 6).
rsph.sample_range: 0.3
