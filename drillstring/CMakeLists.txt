# drillsim_drillstring: the lumped axial-torsional chain integrated with SUNDIALS CVODE.
# Depends on drillsim_core and SUNDIALS only (never on bit_model: the bit is an interface).
# CVODES (CVODE plus quadratures) integrates the energy flows alongside the state.
drillsim_module(NAME drillsim_drillstring DEPS drillsim_core
                SUNDIALS::cvodes SUNDIALS::sunlinsolband SUNDIALS::sunmatrixband SUNDIALS::nvecserial)
