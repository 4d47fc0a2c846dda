# The problem of tests/ic/make_tube_ic.py, built by the shock_tube case: Sod's tube in a periodic
# box [0, 1] (two Riemann problems, at 0.5 and at the wrap), the lattices as the IC file has them.
case: shock_tube
left: {rho: 1.0, p: 1.0}
right: {rho: 0.125, p: 0.1}
x_min: 0.0
x_max: 1.0
x_interface: 0.5
mass: 0.004
boundary: periodic
match_density: false
t_end: 0.1
output.interval: 0.05
