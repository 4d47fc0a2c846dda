# an anchor and an alias: both states are one map, the right one changed by --set
case: shock_tube
left: &state {rho: 1.0, p: 1.0}
right: *state
x_min: -0.4
x_max: 0.4
mass: 0.003
t_end: 0.17
#--set
right.rho=0.25
right.p=0.1795
