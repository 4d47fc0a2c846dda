# The paper's free jet (Section 4.4): a 16 m nozzle (radius 8 m) at the centre of the bottom of a
# 160 m x 160 m x 480 m box, air at 273 K and 101 kPa, injected at 500 m/s. The paper gives no box
# size. The furthest front, RSPH's, reaches 379.4 m by t = 3 s (about half the momentum-balance
# estimate; docs/validation/free_jet.md), so the top outlet stays about 100 m ahead; on the small
# preset a top outlet only 38 m ahead of the front (box.z = 128) moves the front at 0.4 s by less
# than 0.1 % (docs/validation/free_jet.md).
case: free_jet
description: "Free jet, Section 4.4"
spacing: 4.0
box: {x: 160.0, y: 160.0, z: 480.0}
nozzle: {radius: 8.0, speed: 500.0}
ambient: {p: 101000.0, T: 273.0}
jet: {p: 101000.0, T: 273.0}
t_end: 3.0
output.interval: 0.5
checkpoint.interval: 0.1
scheme: rsph
# The recorded runs (cases/results/free_jet) predate the calibrated kernel gradient: this file keeps
# eq. (20)'s plain gradient so that it reproduces them; `--set kernel_gradient=calibrated` runs the
# jet with the calibrated one (docs/design.md, "Kernel gradient").
kernel_gradient: plain
