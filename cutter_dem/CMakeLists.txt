# drillsim_dem: particles, contacts, parallel bonds, walls (engine/), and what is built on the
# engine: the cutter, fluid pressure, genesis, the UCS and cutting scenes, table sweeps.
# Depends on drillsim_core only.
drillsim_module(NAME drillsim_dem DEPS drillsim_core OpenMP::OpenMP_CXX)
# zlib reads the gzip-compressed packing of the standard benchmark (bench/data/settled_xyr.txt.gz).
find_package(ZLIB REQUIRED)
target_link_libraries(drillsim_dem PUBLIC ZLIB::ZLIB)
