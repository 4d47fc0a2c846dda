# A coarse free jet (Section 4.4) for tests and quick looks: 4 m spacing (the nozzle radius is two
# spacings), a 64 m x 64 m x 128 m box, the first 0.15 s.
case: free_jet
description: "Free jet, coarse preset"
spacing: 4.0
box: {x: 64.0, y: 64.0, z: 128.0}
nozzle: {radius: 8.0, speed: 500.0}
ambient: {p: 101000.0, T: 273.0}
jet: {p: 101000.0, T: 273.0}
t_end: 0.15
output.interval: 0.05
scheme: rsph
