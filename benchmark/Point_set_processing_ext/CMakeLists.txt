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
psx_add_executable(polyfit_solvers polyfit_solvers.cpp)
psx_add_executable(orientation_benchmark orientation_benchmark.cpp)
foreach(program neighborhood_benchmark shape_aware_tables kd_tree_query_cost density_weight_studies
        density_benchmark mls_benchmark mls_studies nvt_benchmark nvt_studies vsa_studies vsa_benchmark
        grid_benchmark grid_studies scaling_benchmark polyfit_solvers orientation_benchmark)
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
  # Smoke runs on small inputs, each checked by check_output.py on the figures it prints (a
  # PASS_REGULAR_EXPRESSION would ignore the exit code and accept any number). The speed floors
  # of the issues are ratios at 10^6 points on an idle machine, measured by the full runs
  # (README); at 2-4·10^4 points, with CTest running two tests at once, timing ratios swing by
  # a factor of two, so a smoke run bounds them loosely (a regression of several times fails)
  # and checks the figures that do not depend on timing against their expected values.
  set(check ${PSX_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_output.py)
  # From N to 2N points every function's time should double (quadratic growth would give 4);
  # the floor of the scaling study, 12 from 10^6 to 10^7 points, is 1.2 times linear. Here the
  # bound is 3: at 4,000 points on two threads, with CTest running a second test, a CI run
  # measured 2.66 for an O(N) function (runs of 0.01-0.04 s). One thread, 10,000 points, the
  # best of five runs and no other test at the same time make the timings steadier. Memory: a
  # few hundred bytes a point.
  set(scaling_checks "")
  foreach(f 0 1 2 3 4)
    list(APPEND scaling_checks --json results.${f}.time_ratio < 3 --json results.${f}.bytes_per_point.1 < 1000)
  endforeach()
  add_test(NAME benchmark_scaling_smoke
           COMMAND ${check} ${scaling_checks} --text "\"function\": \"nvt_one_iteration\""
                   -- $<TARGET_FILE:scaling_benchmark> --points 10000 --factor 2 --threads 1 --repeat 5 --json)
  # Alone on the machine: next to another test a 0.1 s run was measured 3.8 times slower at 2N.
  set_tests_properties(benchmark_scaling_smoke PROPERTIES RUN_SERIAL TRUE)
  # Floors at 10^6 (neighborhood_benchmark.md): 16-NN <= 0.6x raw CGAL, PCA <= 0.5x CGAL, size
  # selection <= 2x one 20-NN pass; here 1.5x, 1.5x and 4x (measured 0.9, 0.8, 2.3 under load).
  add_test(NAME benchmark_neighborhood_smoke
           COMMAND ${check} --json knn16_vs_cgal_random < 1.5 --json pca_vs_cgal < 1.5
                   --json size_selection_vs_knn20 < 4 --json two_thread_speedup > 0.4
                   -- $<TARGET_FILE:neighborhood_benchmark> --points 20000 --json)
  # Table B.2 (fandisk, the mesh's vertex normals): every average of E_dim and E_lambda within
  # 0.002 of the thesis's (the largest gap is 0.0015, at a = 0.9, b = 1).
  add_test(NAME study_shape_aware_tables_fandisk
           COMMAND ${check} --text "Table B.2" --pairs "\\*\\*([0-9.]+)\\*\\* / [0-9.]+ \\[([0-9.]+)," 0.002 40
                   -- $<TARGET_FILE:shape_aware_tables> --data ${PSX_DATA_DIR} --models fandisk
                   --out ${CMAKE_CURRENT_BINARY_DIR}/study)
  # The density weights and the curvature fit take less time than CGAL's jet normals (the
  # floors, 0.5x, are for 10^6 points, in the manual); at 20,000 points, 1x.
  add_test(NAME benchmark_density_smoke
           COMMAND ${check} --json vs_jet_1_thread < 1 --json fit_vs_jet_1_thread < 1
                   -- $<TARGET_FILE:density_benchmark> --points 20000 --json)
  # Table 6.3 on 3 thinned cylinders: the default reciprocal RBF weights give smaller normal
  # errors than uniform PCA (the thesis: RBF beats PCA in 85.5 % of 1,000 experiments).
  add_test(NAME study_density_weights_smoke
           COMMAND ${check} --text "Table 6.3"
                   --compare "RBF reciprocal \\(default\\) \\| ([0-9.]+)" < "PCA \\(uniform\\) \\| ([0-9.]+)"
                   -- $<TARGET_FILE:density_weight_studies> --runs 3)
  add_test(NAME benchmark_mls_smoke
           COMMAND ${check} --json vs_jet_1_thread < 1 -- $<TARGET_FILE:mls_benchmark> --points 20000 --json)
  # §7.3's automatic radius on the clean cube (0.29..) and μ^2rad ranking its edges first.
  add_test(NAME study_mls_features
           COMMAND ${check} --text "cube_clean \\| §7.3 \\| 0\\.29[0-9]+ \\| 0\\.09[0-9]+ \\| mu_2rad \\| 1 "
                   -- $<TARGET_FILE:mls_studies> --study features --data ${PSX_DATA_DIR}
                   --out ${CMAKE_CURRENT_BINARY_DIR}/study_mls)
  # The floors of CGAL's samples hold at any size; the time ratio is bounded loosely (above).
  add_test(NAME benchmark_orientation_smoke
           COMMAND ${check} --json ours_agreement >= 0.999 --json oni.ours >= 0.95 --json hippo1.ours >= 0.99
                   --json hippo2.ours >= 0.99 --json kitten.ours >= 0.99 --json hippo1.components == 4
                   --json vs_cgal_mst_1_thread < 1.5
                   -- $<TARGET_FILE:orientation_benchmark> --points 20000 --data ${PSX_DATA_DIR} --json)
  add_test(NAME benchmark_nvt_smoke
           COMMAND ${check} --json vs_bilateral_1_thread < 1.5 -- $<TARGET_FILE:nvt_benchmark> --points 20000 --json)
  # Table 5.1 on few samples: our reconstruction of the octahedron is the octahedron.
  add_test(NAME study_vsa_table_5_1
           COMMAND ${check}
                   --text "\\| octahedron \\| ours \\(point-set VSA\\) \\| 8 \\| 8 \\| [0-9.e+-]+ \\| [0-9.]+e-1[0-9] \\|"
                   --text "\\| dodecahedron \\| ours \\(point-set VSA\\) \\| 12 \\| 36 \\|[^\n]*closed, manifold, 12 proxies"
                   -- $<TARGET_FILE:vsa_studies> --study table5.1 --data ${PSX_DATA_DIR} --samples 2000)
  # 20 proxies on the subdivided model, in less time than CGAL's mesh VSA (0.34x measured).
  add_test(NAME benchmark_vsa_smoke
           COMMAND ${check} --json proxies == 20 --json vs_cgal_mesh_vsa_1_thread < 1
                   -- $<TARGET_FILE:vsa_benchmark> --data ${PSX_DATA_DIR} --subdivisions 0 --proxies 20 --iterations 3 --json)
  # PolyFit's program for the building's 19 planes: CBC solves it to the optimum well inside a
  # 3 s budget (0.24 s idle), GLPK (25.5 s idle) stops at the budget and says what it had.
  add_test(NAME benchmark_polyfit_solvers_smoke
           COMMAND ${check} --json candidate_faces == 642 --json cbc.faces == 96 --json cbc.seconds < 2.5
                   --json glpk.seconds < 4.5 --text "CBC: optimal"
                   --text "GLPK: (feasible at time limit|no solution in time)"
                   -- $<TARGET_FILE:polyfit_solvers> --data ${PSX_DATA_DIR} --budget 3 --json)
  # The scans study on the synthetic L building (the floors of issue 24): 8 planes, ARI >= 0.9,
  # and both of our models the building's 8 faces, closed and intersection-free; PolyFit on
  # the true planes gives the same 8 faces.
  set(closed "closed, manifold, no self-intersection")
  add_test(NAME study_vsa_scans_smoke
           COMMAND ${check}
                   --value "synthetic L \\| ours, thesis \\| 8 \\| ([0-9.]+) \\|" >= 0.9
                   --text "synthetic L \\| ours, thesis \\| 8 \\| [0-9.]+ \\| 8 \\| 20 \\| ${closed}, converged"
                   --text "synthetic L \\| ours, polyfit \\(optimal\\) \\| 8 \\| [0-9.]+ \\| 8 \\| 20 \\| ${closed}, converged"
                   --text "synthetic L \\| PolyFit on the true planes \\(optimal\\) \\| 8 \\| 1.000 \\| 8 \\| 20 \\| ${closed} \\|"
                   -- $<TARGET_FILE:vsa_studies> --study scans --models L --samples 2000)
  # Faces along the region boundary rebuild the U prism; the thesis's angular order does not.
  add_test(NAME study_vsa_nonconvex
           COMMAND ${check}
                   --text "\\| U prism \\| ours \\(boundary chain\\) \\| 10 \\| 28 \\|[^\n]*\\| closed, manifold, 10 proxies \\|"
                   -- $<TARGET_FILE:vsa_studies> --study nonconvex --samples 2000)
  # Table 8.1 on the cube: ours more than halves the noisy input's MAD and D_v (12.5 degrees and
  # 10.4e-3, seeded), and beats CGAL's bilateral smoothing on both (measured 4.47 against 5.32
  # degrees, 1.83e-3 against 4.33e-3). The thesis prints 2.85 and 1.65e-3 for ours.
  set(ours "cube \\| ours \\(0\\.3, 0\\.95, 150\\) \\| ")
  set(noisy "cube \\| noisy input \\| ")
  set(bilateral "cube \\| CGAL bilateral \\(k 16, 3 passes\\) \\| ")
  add_test(NAME study_nvt_table_8_1_cube
           COMMAND ${check} --text "against a sweep"
                   --compare "${ours}([0-9.]+)" < "${bilateral}([0-9.]+)"
                   --compare "${ours}[0-9.]+ \\| [0-9.]+ \\| [0-9.]+ \\| ([0-9.]+)" < "${bilateral}[0-9.]+ \\| [0-9.]+ \\| [0-9.]+ \\| ([0-9.]+)"
                   --compare "${ours}([0-9.]+)" < "${noisy}([0-9.]+)"
                   --value "${ours}([0-9.]+)" < 6.25
                   --value "${ours}[0-9.]+ \\| [0-9.]+ \\| [0-9.]+ \\| ([0-9.]+)" < 5.2
                   -- $<TARGET_FILE:nvt_studies> --study table8.1 --model cube --data ${PSX_DATA_DIR}
                   --out ${CMAKE_CURRENT_BINARY_DIR}/study_nvt)
  # The raw-points study on the cube (no input normals): the defaults keep more near-edge
  # normals within 10 degrees than CGAL's bilateral smoothing from PCA normals and bring the
  # near-edge points closer (measured 0.97 against 0.52, 0.35x against 0.52x; seeded).
  set(raw_ours "cube \\| ours, defaults \\(robust start, tangent planes\\) \\| ")
  set(raw_bilateral "cube \\| CGAL bilateral \\(PCA start, k 16, 3 passes\\) \\| ")
  add_test(NAME study_nvt_raw_cube
           COMMAND ${check} --text "Raw points: no input normals"
                   --compare "${raw_bilateral}([0-9.]+)" < "${raw_ours}([0-9.]+)"
                   --compare "${raw_ours}[0-9.]+ \\| ([0-9.]+)x" < "${raw_bilateral}[0-9.]+ \\| ([0-9.]+)x"
                   --value "${raw_ours}([0-9.]+)" > 0.75
                   --value "${raw_ours}[0-9.]+ \\| ([0-9.]+)x" < 0.6
                   -- $<TARGET_FILE:nvt_studies> --study raw --model cube --data ${PSX_DATA_DIR}
                   --out ${CMAKE_CURRENT_BINARY_DIR}/study_nvt_raw)
  # The grid on 20,000 random points: the one-ring holds 0.45 of the 8 nearest on the uniform
  # input and 0.24 on the torus (seeded inputs: the same every run); re-stabilization after
  # the small motion takes a few rounds, and is faster than a k-d tree rebuild.
  add_test(NAME benchmark_grid_smoke
           COMMAND ${check} --json recall_at_8_ring1 > 0.4 --json recall_at_8_ring1 < 0.5
                   --json inputs.1.ring1_recall_at_8 > 0.2 --json inputs.1.ring1_recall_at_8 < 0.3
                   --json inputs.0.restabilize_rounds < 20 --json restabilize_speedup_vs_rebuild > 1
                   -- $<TARGET_FILE:grid_benchmark> --points 20000 --json)
  # Figure 3.17 on 2 sets: the percentages fall with m, and the thesis's ordering is printed.
  add_test(NAME study_grid_figure_3_17
           COMMAND ${check}
                   --text "\\| \\(d\\) largest energy gain \\| [89][0-9]\\.[0-9]+ \\| [4-7][0-9]\\.[0-9]+ \\|.*\\(d\\) best holds"
                   -- $<TARGET_FILE:grid_studies> --study fig3.17 --sets 2 --placements 3)
  # On the fandisk's vertices the one-ring finds about 0.3 of the 8 nearest, the two-ring half.
  add_test(NAME study_grid_quality_3d
           COMMAND ${check} --text "\\| fandisk \\| 6475 \\| 0\\.[23][0-9]* \\| 0\\.[45][0-9]* \\|"
                   -- $<TARGET_FILE:grid_studies> --study quality3d --data ${PSX_DATA_DIR})
  # Ch. 2: CGAL's Kd_tree examines about (k^(1/d) + b^(1/d))^d records per query, the bound;
  # on 10^4 points 20 of 192 configurations exceed it (63 of 384 in the full study).
  add_test(NAME study_kd_tree_query_cost_smoke
           COMMAND ${check} --value "([0-9]+) of 192 configurations examine more records than the bound" < 48
                   -- $<TARGET_FILE:kd_tree_query_cost> --max-points 10000 --out ${CMAKE_CURRENT_BINARY_DIR}/study)
endif()

psx_fail_on_sanitizer_reports()
