# Test 2 of Table 1 (Cao, Patra & Pitman): left rarefaction, contact, right shock; density falls across the contact.
case: shock_tube
description: "Table 1, Test 2: left rarefaction, contact, right shock; density falls across the contact"
gamma: 1.4
left:  {rho: 1.0, p: 1.0, v: 0}
right: {rho: 0.5, p: 0.2, v: 0}
x_min: -0.4
x_max: 0.4
x_interface: 0.0
mass: 0.003
t_end: 0.2
boundary: far_field
scheme: rsph
