# The campaign room: grids of trials in one SQLite database, run by threads or MPI ranks.
add_library(ys_campaign STATIC
  campaign_plan.cpp
  campaign_spec.cpp
  cost_model.cpp
  packing_blob.cpp
  interrupt.cpp
  progress.cpp
  status_export.cpp
  run_campaign.cpp
  runner_lease.cpp
  sqlite_db.cpp
  store.cpp
  store_dump.cpp
  store_union.cpp
  analysis_input.cpp
  analysis_options.cpp
  thread_runner.cpp
  trial_records.cpp
  work_plan.cpp)
find_package(ZLIB REQUIRED)
target_link_libraries(ys_campaign PUBLIC ys_protocol ys_analysis SQLite::SQLite3 PRIVATE ys_warnings ZLIB::ZLIB)
find_package(Threads REQUIRED)
target_link_libraries(ys_campaign PUBLIC Threads::Threads)
# MPI is optional: without it `campaign run` is the thread runner and everything else works.
if(MPI_CXX_FOUND)
  target_sources(ys_campaign PRIVATE mpi_runner.cpp)
  target_link_libraries(ys_campaign PUBLIC MPI::MPI_CXX)
  target_compile_definitions(ys_campaign PRIVATE YS_HAVE_MPI)
endif()
