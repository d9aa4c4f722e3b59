# Speed benchmarks (ours vs references, one process, printed ratios) and thesis studies.
psx_add_executable(neighborhood_benchmark neighborhood_benchmark.cpp)
psx_add_executable(shape_aware_tables shape_aware_tables.cpp)
psx_add_executable(kd_tree_query_cost kd_tree_query_cost.cpp)
psx_add_executable(density_weight_studies density_weight_studies.cpp)
psx_add_executable(density_benchmark density_benchmark.cpp)

if(PSX_BUILD_TESTS)
  # Smoke runs on small inputs: the programs work; the figures come from full runs (README).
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
  add_test(NAME study_kd_tree_query_cost_smoke
           COMMAND kd_tree_query_cost --max-points 10000 --out ${CMAKE_CURRENT_BINARY_DIR}/study)
endif()
