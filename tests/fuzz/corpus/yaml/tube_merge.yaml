# a merge key
case: shock_tube
left: &state {rho: 1.0, p: 1.0, v: 0}
right:
  <<: *state
  rho: 0.25
x_min: -0.4
x_max: 0.4
mass: 0.003
t_end: 0.17
