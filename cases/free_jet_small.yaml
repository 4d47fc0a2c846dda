# A coarse free jet (Section 4.4) for tests and quick looks: 4 m spacing (the nozzle radius is two
# spacings), a 64 m x 64 m x 192 m box, the first 0.4 s. Both orderings of Figs. 12-13 (front shorter
# for larger alpha; RSPH ahead of GSPH) hold at t = 0.4 s (docs/validation/free_jet.md).
case: free_jet
description: "Free jet, coarse preset"
spacing: 4.0
box: {x: 64.0, y: 64.0, z: 192.0}
nozzle: {radius: 8.0, speed: 500.0}
ambient: {p: 101000.0, T: 273.0}
jet: {p: 101000.0, T: 273.0}
t_end: 0.4
output.interval: 0.1
checkpoint.interval: 0.1
scheme: rsph
# Plain kernel gradient, like cases/free_jet.yaml, whose recorded runs predate the calibrated one.
kernel_gradient: plain
