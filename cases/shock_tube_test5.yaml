# Test 5 of Table 1 (Cao, Patra & Pitman): two strong rarefactions, near vacuum at the centre (Sjogreen-like).
case: shock_tube
description: "Table 1, Test 5: two strong rarefactions, near vacuum at the centre (Sjogreen-like)"
dimension: 1
gamma: 1.4
left:  {rho: 1.0, p: 0.4, v: -2.0}
right: {rho: 1.0, p: 0.4, v: 2.0}
x_min: -0.4
x_max: 0.4
x_interface: 0.0
mass: 0.003
t_end: 0.18
boundary: far_field
scheme: rsph
