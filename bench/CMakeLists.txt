# Whole-run benchmark against the LAMMPS peer (run by bench/compare_lammps.sh), the N-scaling of
# a periodic bulk, and (when Google Benchmark is installed) kernel microbenchmarks.
add_executable(shear_throughput shear_throughput.cpp)
target_link_libraries(shear_throughput PRIVATE ys_engine)

add_executable(bulk_scaling bulk_scaling.cpp)
target_link_libraries(bulk_scaling PRIVATE ys_engine)

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(micro_kernels micro_kernels.cpp)
  target_link_libraries(micro_kernels PRIVATE ys_engine benchmark::benchmark)
endif()
