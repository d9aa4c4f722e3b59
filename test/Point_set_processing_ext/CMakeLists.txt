find_package(Catch2 2 REQUIRED)
include(Catch)

# One executable for all unit tests: CGAL headers compile slowly, so fewer executables is faster.
psx_add_executable(psx_tests
  test_main.cpp
  test_named_parameters.cpp
  test_neighborhoods.cpp
  test_shape_aware_neighborhoods.cpp
  test_synthetic_point_sets.cpp
  test_estimate_pca_normals.cpp
  test_estimate_robust_normals.cpp
  test_orient_normals.cpp
  test_mesh_vertex_normals.cpp
  test_directional_density.cpp
  test_mls_projection.cpp
  test_mls_feature_measures.cpp
  test_normal_voting_tensor.cpp
  test_nvt_denoise_point_set.cpp
  test_quality_metrics.cpp
  test_point_set_shape_approximation.cpp
  test_neighborhood_grid.cpp
  test_cancellation.cpp
  test_mixed_integer_program_traits.cpp)
target_link_libraries(psx_tests PRIVATE Catch2::Catch2)
catch_discover_tests(psx_tests)

# An outside project builds against the installed package (install + find_package + link).
add_test(NAME install_and_consume
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)

# The figure renderer (scripts/psx_figures.py): a small labelled point set from ASCII
# and binary PLY, and a mesh, rendered and checked pixel by pixel for the label colors.
add_test(NAME figures_render_small
         COMMAND ${PSX_PYTHON} ${PROJECT_SOURCE_DIR}/test/figures/check_figure.py ${PROJECT_SOURCE_DIR}/scripts
                 ${CMAKE_CURRENT_BINARY_DIR}/figures)

# The manual's main page lists every example (each built and run above) and every named parameter.
add_test(NAME doc_lists_every_example_and_parameter
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR}
                 -P ${PROJECT_SOURCE_DIR}/doc/Point_set_processing_ext/check_doc_lists.cmake)

psx_fail_on_sanitizer_reports()
