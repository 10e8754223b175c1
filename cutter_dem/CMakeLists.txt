# drillsim_dem: particles, contacts, parallel bonds, walls (engine/), and what is built on the
# engine: the cutter, fluid pressure, genesis, the UCS and cutting scenes, table sweeps.
# Depends on drillsim_core only.
drillsim_module(NAME drillsim_dem DEPS drillsim_core OpenMP::OpenMP_CXX)
