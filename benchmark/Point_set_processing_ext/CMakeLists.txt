# Speed benchmarks (ours vs references, one process, printed ratios) and thesis studies.
psx_add_executable(neighborhood_benchmark neighborhood_benchmark.cpp)
psx_add_executable(shape_aware_tables shape_aware_tables.cpp)
psx_add_executable(kd_tree_query_cost kd_tree_query_cost.cpp)
psx_add_executable(density_weight_studies density_weight_studies.cpp)
psx_add_executable(density_benchmark density_benchmark.cpp)
psx_add_executable(mls_benchmark mls_benchmark.cpp)
psx_add_executable(mls_studies mls_studies.cpp)
psx_add_executable(nvt_benchmark nvt_benchmark.cpp)
psx_add_executable(nvt_studies nvt_studies.cpp)
psx_add_executable(vsa_studies vsa_studies.cpp)
psx_add_executable(vsa_benchmark vsa_benchmark.cpp)
psx_add_executable(grid_benchmark grid_benchmark.cpp)
psx_add_executable(grid_studies grid_studies.cpp)
psx_add_executable(scaling_benchmark scaling_benchmark.cpp)
foreach(program neighborhood_benchmark shape_aware_tables kd_tree_query_cost density_weight_studies
        density_benchmark mls_benchmark mls_studies nvt_benchmark nvt_studies vsa_studies vsa_benchmark
        grid_benchmark grid_studies scaling_benchmark)
  target_link_libraries(${program} PRIVATE psx_studies)
endforeach()
# PCL is the MLS reference of the benchmark only (libpcl-dev); without it the benchmark compares
# with CGAL's jet smoothing alone.
# Found by hand: PCL's CMake package configures VTK, whose targets fail on this system.
find_path(PSX_PCL_INCLUDE_DIR pcl/surface/mls.h PATH_SUFFIXES pcl-1.15 pcl-1.14 pcl-1.13 pcl-1.12)
find_path(PSX_FLANN_INCLUDE_DIR flann/flann.hpp)
foreach(component common search kdtree octree surface)
  find_library(PSX_PCL_${component}_LIBRARY pcl_${component})
  list(APPEND psx_pcl_libraries ${PSX_PCL_${component}_LIBRARY})
endforeach()
find_library(PSX_LZ4_LIBRARY lz4)
find_package(OpenMP QUIET)
if(PSX_PCL_INCLUDE_DIR AND PSX_FLANN_INCLUDE_DIR AND PSX_PCL_surface_LIBRARY AND PSX_PCL_search_LIBRARY
   AND PSX_PCL_kdtree_LIBRARY AND PSX_PCL_common_LIBRARY AND PSX_PCL_octree_LIBRARY AND PSX_LZ4_LIBRARY
   AND OpenMP_CXX_FOUND)
  target_compile_definitions(mls_benchmark PRIVATE PSX_WITH_PCL)
  target_include_directories(mls_benchmark SYSTEM PRIVATE ${PSX_PCL_INCLUDE_DIR} ${PSX_FLANN_INCLUDE_DIR})
  target_link_libraries(mls_benchmark PRIVATE ${psx_pcl_libraries} ${PSX_LZ4_LIBRARY} OpenMP::OpenMP_CXX)
  # -fopenmp (for PCL's threads) makes the shared precompiled header unusable here.
  set_source_files_properties(mls_benchmark.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
  message(STATUS "mls_benchmark: with PCL from ${PSX_PCL_INCLUDE_DIR}")
else()
  message(STATUS "mls_benchmark: PCL not found, comparing with CGAL's jet smoothing only")
endif()

if(PSX_BUILD_TESTS)
  # Smoke runs on small inputs: the programs work; the figures come from full runs (README).
  add_test(NAME benchmark_scaling_smoke COMMAND scaling_benchmark --points 4000 --factor 2 --repeat 2 --json)
  set_tests_properties(benchmark_scaling_smoke PROPERTIES PASS_REGULAR_EXPRESSION "\"function\": \"nvt_one_iteration\"")
  add_test(NAME benchmark_neighborhood_smoke COMMAND neighborhood_benchmark --points 20000 --json)
  set_tests_properties(benchmark_neighborhood_smoke PROPERTIES
    PASS_REGULAR_EXPRESSION "\"knn16_vs_cgal_random\": [0-9.]+.*\"two_thread_speedup\": [0-9.]+")
  add_test(NAME study_shape_aware_tables_fandisk
           COMMAND shape_aware_tables --data ${PSX_DATA_DIR} --models fandisk --out ${CMAKE_CURRENT_BINARY_DIR}/study)
  set_tests_properties(study_shape_aware_tables_fandisk PROPERTIES PASS_REGULAR_EXPRESSION "Table B.2")
  add_test(NAME benchmark_density_smoke COMMAND density_benchmark --points 20000 --json)
  set_tests_properties(benchmark_density_smoke PROPERTIES PASS_REGULAR_EXPRESSION "\"vs_jet_1_thread\": [0-9.]+")
  add_test(NAME study_density_weights_smoke COMMAND density_weight_studies --runs 3)
  set_tests_properties(study_density_weights_smoke PROPERTIES PASS_REGULAR_EXPRESSION "Table 6.3")
  add_test(NAME benchmark_mls_smoke COMMAND mls_benchmark --points 20000 --json)
  set_tests_properties(benchmark_mls_smoke PROPERTIES PASS_REGULAR_EXPRESSION "\"vs_jet_1_thread\": [0-9.]+")
  add_test(NAME study_mls_features
           COMMAND mls_studies --study features --data ${PSX_DATA_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/study_mls)
  set_tests_properties(study_mls_features PROPERTIES PASS_REGULAR_EXPRESSION "cube_clean \\| 0\\.29[0-9]+ \\| 0\\.09[0-9]+ \\| mu_2rad \\| 1 ")
  add_test(NAME benchmark_nvt_smoke COMMAND nvt_benchmark --points 20000 --json)
  set_tests_properties(benchmark_nvt_smoke PROPERTIES PASS_REGULAR_EXPRESSION "\"vs_bilateral_1_thread\": [0-9.]+")
  # Table 5.1 on few samples: our reconstruction of the octahedron is the octahedron.
  add_test(NAME study_vsa_table_5_1 COMMAND vsa_studies --study table5.1 --data ${PSX_DATA_DIR} --samples 2000)
  set_tests_properties(study_vsa_table_5_1 PROPERTIES
    PASS_REGULAR_EXPRESSION "\\| octahedron \\| ours \\(point-set VSA\\) \\| 8 \\| 8 \\| [0-9.e+-]+ \\| [0-9.]+e-1[0-9] \\|")
  add_test(NAME benchmark_vsa_smoke
           COMMAND vsa_benchmark --data ${PSX_DATA_DIR} --subdivisions 0 --proxies 20 --iterations 3 --json)
  set_tests_properties(benchmark_vsa_smoke PROPERTIES PASS_REGULAR_EXPRESSION "\"vs_cgal_mesh_vsa_1_thread\": [0-9.]+")
  # Faces along the region boundary rebuild the U prism; the thesis's angular order does not.
  add_test(NAME study_vsa_nonconvex COMMAND vsa_studies --study nonconvex --samples 2000)
  set_tests_properties(study_vsa_nonconvex PROPERTIES
    PASS_REGULAR_EXPRESSION "\\| U prism \\| ours \\(boundary chain\\) \\| 10 \\| 28 \\|[^\n]*\\| closed, manifold, 10 proxies \\|")
  add_test(NAME study_nvt_table_8_1_cube
           COMMAND nvt_studies --study table8.1 --model cube --data ${PSX_DATA_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/study_nvt)
  set_tests_properties(study_nvt_table_8_1_cube PROPERTIES
    PASS_REGULAR_EXPRESSION "cube \\| ours \\(0\\.3, 0\\.95, 150\\) \\| [0-9.]+ \\|.*against a sweep")
  add_test(NAME benchmark_grid_smoke COMMAND grid_benchmark --points 20000 --json)
  set_tests_properties(benchmark_grid_smoke PROPERTIES
    PASS_REGULAR_EXPRESSION "\"build_speedup_vs_kdtree\": [0-9.]+, \"query_speedup_vs_knn\": [0-9.]+, \"recall_at_8_ring1\": 0\\.[0-9]+")
  # Figure 3.17 on 2 sets: the percentages fall with m, and the thesis's ordering is printed.
  add_test(NAME study_grid_figure_3_17 COMMAND grid_studies --study fig3.17 --sets 2 --placements 3)
  set_tests_properties(study_grid_figure_3_17 PROPERTIES
    PASS_REGULAR_EXPRESSION "\\| \\(d\\) largest energy gain \\| [89][0-9]\\.[0-9]+ \\| [4-7][0-9]\\.[0-9]+ \\|.*\\(d\\) best holds")
  # On the fandisk's vertices the one-ring finds about 0.3 of the 8 nearest, the two-ring half.
  add_test(NAME study_grid_quality_3d COMMAND grid_studies --study quality3d --data ${PSX_DATA_DIR})
  set_tests_properties(study_grid_quality_3d PROPERTIES
    PASS_REGULAR_EXPRESSION "\\| fandisk \\| 6475 \\| 0\\.[23][0-9]* \\| 0\\.[45][0-9]* \\|")
  add_test(NAME study_kd_tree_query_cost_smoke
           COMMAND kd_tree_query_cost --max-points 10000 --out ${CMAKE_CURRENT_BINARY_DIR}/study)
endif()

psx_fail_on_sanitizer_reports()
