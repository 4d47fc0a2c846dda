# Test 5 of Table 1 (Cao, Patra & Pitman): two strong rarefactions, near vacuum at the centre (Sjogreen-like).
case: shock_tube
description: "Table 1, Test 5: two strong rarefactions, near vacuum at the centre (Sjogreen-like)"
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
# RSPH samples a narrower range here too. With w = 0.6 the two particles at the centre are cooled
# through the outer states of their far, receding neighbours until e < 0 (at t ~ 0.1 for cfl 0.2-0.25);
# w = 0.3 is stable for cfl 0.2-0.3 (measured: docs/design.md, "Sample range").
rsph.sample_range: 0.3
