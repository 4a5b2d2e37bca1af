# Whole-run benchmark against the LAMMPS peer (run by bench/compare_lammps.sh).
add_executable(shear_throughput shear_throughput.cpp)
target_link_libraries(shear_throughput PRIVATE ys_engine)
