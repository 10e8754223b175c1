# drillsim_bit: bit layouts, rings and overlaps, ROP, torque, MSE, force distribution, stability.
# Depends on drillsim_core only (it reads surrogate tables, never the DEM).
drillsim_module(NAME drillsim_bit DEPS drillsim_core)
