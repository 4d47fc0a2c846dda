case: shock_tube
left:  {rho: 1.0,   p: 1.0, v: 0.0}
right: {rho: 0.125, p: 0.1, v: 0.0}
x_min: -0.5
x_max: 0.5
mass: 0.001
t_end: 0.2
output: {interval: 0.05}
#--set
scheme=gsph
gsph.order=2
riemann=exact
checkpoint.interval=0.1
