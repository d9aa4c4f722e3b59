# One short program per public header; each runs on generated data and is a CTest test.
set(psx_examples
  Kd_tree_search_example
  neighborhoods_example
  named_parameters_example
  shape_aware_neighborhoods_example
  synthetic_point_sets_example
  estimate_pca_normals_example
  estimate_robust_normals_example
  orient_normals_example
  mesh_vertex_normals_example
  density_weights_example
  principal_curvatures_example
  mls_projection_example
  mls_feature_measures_example
  nvt_denoise_point_set_example
  quality_metrics_example
  Point_set_shape_approximation_example
  Neighborhood_grid_example)
foreach(example IN LISTS psx_examples)
  psx_add_executable(${example} ${example}.cpp)
  if(PSX_BUILD_TESTS)
    add_test(NAME example_${example} COMMAND ${example})
  endif()
endforeach()

find_package(PNG)
if(PNG_FOUND)
  psx_add_executable(kd_tree_mondrian_example kd_tree_mondrian_example.cpp)
  target_link_libraries(kd_tree_mondrian_example PRIVATE PNG::PNG)
  if(PSX_BUILD_TESTS)
    add_test(NAME example_kd_tree_mondrian_example
             COMMAND kd_tree_mondrian_example ${CMAKE_CURRENT_BINARY_DIR}/mondrian.png)
  endif()
endif()

psx_fail_on_sanitizer_reports()
