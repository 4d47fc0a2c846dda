# Test 3 of Table 1 (Cao, Patra & Pitman): double expansion.
case: shock_tube
description: "Table 1, Test 3: double expansion"
gamma: 1.4
left:  {rho: 2.0, p: 1.95, v: -1.0}
right: {rho: 1.0, p: 1.95, v: 1.0}
x_min: -0.4
x_max: 0.4
x_interface: 0.0
mass: 0.006
t_end: 0.13
boundary: far_field
scheme: rsph
