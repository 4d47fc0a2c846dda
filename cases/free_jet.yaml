# The paper's free jet (Section 4.4): a 16 m nozzle (radius 8 m) at the centre of the bottom of a
# 160 m x 160 m x 960 m box, air at 273 K and 101 kPa, injected at 500 m/s. The box is tall enough
# for the momentum-balance head speed (250 m/s: the front at ~750 m at t = 3 s).
case: free_jet
description: "Free jet, Section 4.4"
spacing: 4.0
box: {x: 160.0, y: 160.0, z: 960.0}
nozzle: {radius: 8.0, speed: 500.0}
ambient: {p: 101000.0, T: 273.0}
jet: {p: 101000.0, T: 273.0}
t_end: 3.0
output.interval: 0.5
checkpoint.interval: 0.1
scheme: rsph
