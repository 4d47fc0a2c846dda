# The same problem from the IC file that tests/ic/make_tube_ic.py writes (the test passes its
# path with --set file=...).
case: initial_conditions
file: tube_ic.h5
boundary: periodic
t_end: 0.1
output.interval: 0.05
