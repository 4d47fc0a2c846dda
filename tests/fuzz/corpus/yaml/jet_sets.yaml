case: free_jet
spacing: 4.0
box: {x: 64.0, y: 64.0, z: 192.0}
nozzle: {radius: 8.0, speed: 500.0}
ambient: {p: 101000.0, T: 273.0}
jet: {p: 101000.0, T: 273.0}
t_end: 0.4
#--set
gravity=9.81
scheme=sph
sph.alpha=1
