# The code shared by the studies, the benchmarks and psx: the neighborhood grid's experiments,
# the benchmarks' timing support and the JSON writer of the machine-readable summaries.
add_library(psx_studies STATIC grid_experiments.cpp)
target_include_directories(psx_studies PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(psx_studies PUBLIC psx_pch)
target_precompile_headers(psx_studies REUSE_FROM psx_pch_host)
