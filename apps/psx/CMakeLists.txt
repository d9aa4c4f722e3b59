psx_add_executable(psx main.cpp cli.cpp shared_steps.cpp
  commands/normals.cpp commands/neighborhoods.cpp commands/density.cpp commands/curvature.cpp commands/mls.cpp
  commands/features.cpp commands/denoise.cpp commands/compare.cpp commands/vsa.cpp commands/grid.cpp
  pipeline/pipeline.cpp pipeline/stages.cpp pipeline/report.cpp pipeline/figures.cpp)
target_link_libraries(psx PRIVATE psx_studies)
# The figures of `psx pipeline` come from scripts/psx_figures.py: installed next to psx, found
# in the source tree when run from the build tree.
target_compile_definitions(psx PRIVATE PSX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
install(TARGETS psx RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/scripts/psx_figures.py DESTINATION ${CMAKE_INSTALL_DATADIR}/Point_set_processing_ext)

# The fuzz target of psx's input path. psx_fuzz_replay runs it, with any compiler,
# on the files it is given: CTest gives it the committed corpus (seeds and the inputs that once
# failed). psx_fuzz is the libFuzzer build with sanitizers (clang, -DPSX_FUZZ=ON; scripts/fuzz).
psx_add_executable(psx_fuzz_replay fuzz/fuzz_psx_input.cpp)
target_compile_definitions(psx_fuzz_replay PRIVATE PSX_FUZZ_REPLAY)
if(PSX_FUZZ)
  add_executable(psx_fuzz fuzz/fuzz_psx_input.cpp)
  target_link_libraries(psx_fuzz PRIVATE CGAL::Point_set_processing_ext)
  target_compile_options(psx_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -g)
  target_link_options(psx_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
endif()

if(PSX_BUILD_TESTS)
  file(GLOB fuzz_corpus ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/*)
  add_test(NAME psx_fuzz_corpus_replay COMMAND psx_fuzz_replay ${fuzz_corpus})
  # Exit codes on bad input (DESIGN §6): 3 for unreadable or invalid input, 2 for usage errors.
  set(bad ${CMAKE_CURRENT_BINARY_DIR}/bad_inputs)
  file(MAKE_DIRECTORY ${bad})
  file(WRITE ${bad}/garbage.ply "this is not a point set ~~ 0xDEADBEEF @@@\n")
  file(WRITE ${bad}/truncated.ply "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n")
  file(WRITE ${bad}/empty.xyz "")
  file(WRITE ${bad}/nan.xyz "0 0 0\nnan 1 2\n1 1 1\n0 1 0\n1 0 0\n0 0 1\n1 1 0\n0 1 1\n")
  file(WRITE ${bad}/ok.xyz "0 0 0\n1 0 0\n0 1 0\n1 1 0\n0.5 0.5 0.1\n0.2 0.7 0\n0.7 0.2 0\n0.9 0.9 0.05\n0.1 0.3 0\n0.3 0.1 0\n")
  foreach(case missing garbage truncated empty nan)
    set(input ${bad}/${case}.xyz)
    if(case STREQUAL "garbage" OR case STREQUAL "truncated")
      set(input ${bad}/${case}.ply)
    endif()
    add_test(NAME psx_bad_input_${case} COMMAND psx normals ${input} ${bad}/out_${case}.ply)
    set_tests_properties(psx_bad_input_${case} PROPERTIES
      PASS_REGULAR_EXPRESSION "psx: cannot read|psx: invalid input")
    add_test(NAME psx_bad_input_${case}_exit_code
             COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:psx> -DEXPECTED=3
                     "-DARGS=normals;${input};${bad}/out_${case}.ply"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_code.cmake)
  endforeach()
  add_test(NAME psx_usage_error COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:psx> -DEXPECTED=2
           "-DARGS=neighborhoods;${bad}/ok.xyz;${bad}/out.ply;--sigmoid-a;1.5"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_code.cmake)
  add_test(NAME psx_grid_study_bad_sets COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:psx> -DEXPECTED=2
           "-DARGS=grid-study;--sets;0" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_code.cmake)
  # Value tests (check_psx.py): each case runs psx on an input with a known answer and checks
  # what it printed and wrote against that answer or a stated floor.
  foreach(case normals neighborhoods density curvature mls features denoise compare vsa vsa_bounded_list vsa_building
               grid_study grid_bench help)
    add_test(NAME psx_check_${case}
             COMMAND ${PSX_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_psx.py ${case} --psx $<TARGET_FILE:psx>
                     --scripts ${PROJECT_SOURCE_DIR}/scripts --data ${PSX_DATA_DIR}
                     --work ${CMAKE_CURRENT_BINARY_DIR}/check_${case})
  endforeach()
  # The malformed-input corpus: no crash, exit codes 0/2/3/4, malformed refused.
  add_test(NAME psx_malformed_corpus
           COMMAND ${CMAKE_COMMAND} -DPSX=$<TARGET_FILE:psx> -DDIR=${CMAKE_CURRENT_BINARY_DIR}/corpus
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_corpus.cmake)
  add_test(NAME psx_unknown_command COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:psx> -DEXPECTED=2
           "-DARGS=frobnicate" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_code.cmake)
  add_test(NAME psx_density_bad_weights COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:psx> -DEXPECTED=2
           "-DARGS=density;${bad}/ok.xyz;${bad}/out.ply;--weights;magic"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_code.cmake)
  add_test(NAME psx_density_garbage_input COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:psx> -DEXPECTED=3
           "-DARGS=density;${bad}/garbage.ply;${bad}/out.ply"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_code.cmake)
  add_test(NAME psx_mls_bad_degree COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:psx> -DEXPECTED=2
           "-DARGS=mls;${bad}/ok.xyz;${bad}/out.ply;--degree;5"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_code.cmake)
  add_test(NAME psx_mls_radius_and_auto COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:psx> -DEXPECTED=2
           "-DARGS=mls;${bad}/ok.xyz;${bad}/out.ply;--radius;0.1;--auto"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_code.cmake)
  add_test(NAME psx_mls_garbage_input COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:psx> -DEXPECTED=3
           "-DARGS=mls;${bad}/garbage.ply;${bad}/out.ply"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_code.cmake)
  add_test(NAME psx_features_bad_measure COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:psx> -DEXPECTED=2
           "-DARGS=features;${bad}/ok.xyz;${bad}/out.ply;--measure;curvature"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_code.cmake)
  add_test(NAME psx_denoise_tau_and_auto COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:psx> -DEXPECTED=2
           "-DARGS=denoise;${bad}/ok.xyz;${bad}/out.ply;--tau;0.2;--auto"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_code.cmake)
  add_test(NAME psx_denoise_garbage_input COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:psx> -DEXPECTED=3
           "-DARGS=denoise;${bad}/garbage.ply;${bad}/out.ply"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_code.cmake)
  add_test(NAME psx_vsa_bad_kappa COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:psx> -DEXPECTED=2
           "-DARGS=vsa;${bad}/ok.xyz;${bad}/out.off;--kappa;-1"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_code.cmake)
  add_test(NAME psx_vsa_garbage_input COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:psx> -DEXPECTED=3
           "-DARGS=vsa;${bad}/garbage.ply;${bad}/out.off"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_code.cmake)
  add_test(NAME psx_normals_bad_backend COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:psx> -DEXPECTED=2
           "-DARGS=normals;${bad}/ok.xyz;${bad}/out.ply;--backend;octree"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_code.cmake)
  # The demo's pipeline: the report's table and a rendered figure per stage; on
  # the cube, VSA finds its 6 faces and the reconstruction closes.
  add_test(NAME psx_pipeline COMMAND ${CMAKE_COMMAND} -DPSX=$<TARGET_FILE:psx> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/pipeline_out
           "-DEXPECT=| stage | what | seconds | metrics |;| reconstruction | polygonal surface;6 proxies;6 faces, closed;Figures rendered;![normals](stage1_normals_normal_error.png)"
           "-DFILES=pipeline.ply;stage6_reconstruction.off;stage0_input_true_label.png;stage1_normals_normal_error.png;stage2_sizes_e_dim.png;stage3_denoised_feature.png;stage4_features_mu_dist.png;stage5_vsa_proxy.png;stage6_reconstruction.png"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/check_pipeline.cmake)
  # A user's file: no ground truth, stages switched off, their parameters set.
  add_test(NAME psx_pipeline_user_file COMMAND ${CMAKE_COMMAND} -DPSX=$<TARGET_FILE:psx> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/pipeline_fandisk
           "-DARGS=${PSX_DATA_DIR}/meshes/fandisk.off;--skip;denoise,features;--kappa;0.05;--k;12;--no-figures"
           "-DEXPECT=No ground truth;| denoise | skipped: --skip denoise;| features | skipped;kappa 0.05;PCA, k = 12;Figures not rendered (--no-figures)"
           "-DFILES=pipeline.ply;stage5_vsa.ply"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/check_pipeline.cmake)
  add_test(NAME psx_pipeline_bad_stage COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:psx> -DEXPECTED=2
           "-DARGS=pipeline;--skip;normals,colors" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_code.cmake)
endif()

psx_fail_on_sanitizer_reports()
