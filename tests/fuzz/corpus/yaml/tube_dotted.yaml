case: shock_tube
left.rho: 1.0
left.p: 1.0
right.rho: 0.25
right.p: 0.1795
x_min: -0.4
x_max: 0.4
x_interface: 0.0
mass: 3e-3
t_end: 0.17
boundary: periodic
match_density: false
sph: {alpha: 0.5, beta: 1.0, eta: 0.1, energy_form: own_pressure}
rsph: {sequence: uniform, seed: 7, sample_range: 0.7}
h_max_iterations: 60
kernel_gradient: plain
integrator: symplectic_euler
