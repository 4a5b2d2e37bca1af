# microbenchmarks: added with the performance issue
