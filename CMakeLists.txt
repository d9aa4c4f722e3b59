cmake_minimum_required(VERSION 3.16)

# The version is written once, in version.h; read it from there.
file(STRINGS include/CGAL/Point_set_processing_ext/version.h psx_version_lines
     REGEX "#define CGAL_POINT_SET_PROCESSING_EXT_VERSION_(MAJOR|MINOR|PATCH) ")
foreach(line IN LISTS psx_version_lines)
  string(REGEX MATCH "(MAJOR|MINOR|PATCH) ([0-9]+)" _ "${line}")
  set(psx_version_${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
endforeach()

project(CGAL_Point_set_processing_ext
        VERSION ${psx_version_MAJOR}.${psx_version_MINOR}.${psx_version_PATCH}
        LANGUAGES CXX)

option(PSX_BUILD_TESTS "Build the Catch2 test suite" ON)
option(PSX_BUILD_EXAMPLES "Build the examples" ON)
option(PSX_BUILD_BENCHMARKS "Build the benchmarks and studies" ON)
option(PSX_BUILD_APPS "Build the psx command line tool" ON)
option(PSX_BUILD_DOC "Add the doc target (Doxygen)" ON)
option(PSX_BUILD_PYTHON "Build the Python module point_set_processing_ext where pybind11 is found" ON)
option(PSX_SANITIZERS "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PSX_THREAD_SANITIZER "Build everything with ThreadSanitizer (the Parallel_tag paths)" OFF)
option(PSX_FUZZ "Build the libFuzzer target psx_fuzz (clang only; scripts/fuzz)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)

# The mixed-integer solvers of the PolyFit reconstruction (mixed_integer_program_traits.h):
# GLPK through CGAL's support target, COIN-OR CBC through pkg-config. scripts/setup installs both;
# without them the package builds, and the reconstruction reports that no solver is compiled in.
find_package(GLPK QUIET)
include(CGAL_GLPK_support)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(CBC QUIET IMPORTED_TARGET cbc)
endif()

# --- the header-only library -------------------------------------------------------------------
add_library(Point_set_processing_ext INTERFACE)
add_library(CGAL::Point_set_processing_ext ALIAS Point_set_processing_ext)
target_include_directories(Point_set_processing_ext INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(Point_set_processing_ext INTERFACE cxx_std_17)
target_link_libraries(Point_set_processing_ext INTERFACE CGAL::CGAL Eigen3::Eigen TBB::tbb)
# CGAL enables its Eigen and TBB code paths (Eigen diagonalization, Parallel_tag) on these macros.
target_compile_definitions(Point_set_processing_ext INTERFACE CGAL_EIGEN3_ENABLED CGAL_LINKED_WITH_TBB)

# The library with the solvers it found: link this target to get `CGAL_USE_GLPK` and
# `CGAL_POINT_SET_PROCESSING_EXT_USE_CBC` with their libraries (a build-tree target).
add_library(Point_set_processing_ext_MIP INTERFACE)
add_library(CGAL::Point_set_processing_ext_MIP ALIAS Point_set_processing_ext_MIP)
target_link_libraries(Point_set_processing_ext_MIP INTERFACE Point_set_processing_ext)
if(TARGET CGAL::GLPK_support)
  target_link_libraries(Point_set_processing_ext_MIP INTERFACE CGAL::GLPK_support)
endif()
if(CBC_FOUND)
  target_link_libraries(Point_set_processing_ext_MIP INTERFACE PkgConfig::CBC)
  target_compile_definitions(Point_set_processing_ext_MIP INTERFACE CGAL_POINT_SET_PROCESSING_EXT_USE_CBC)
endif()
message(STATUS "MIP solvers for PolyFit: GLPK ${GLPK_FOUND}, CBC ${CBC_FOUND}")

if(PSX_SANITIZERS)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PSX_THREAD_SANITIZER)
  # The package's Parallel_tag loops on std::thread (see internal/parallel_chunks.h); TBB's own
  # races are suppressed at run time (cmake/tsan.supp).
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_compile_definitions(CGAL_POINT_SET_PROCESSING_EXT_STD_THREADS)
  add_link_options(-fsanitize=thread)
endif()

# A test that passes on PASS_REGULAR_EXPRESSION ignores its exit code, so a sanitizer report
# printed after the matched line (a leak found at exit, say) would go unseen. Each folder that
# adds tests calls this last: in sanitizer builds its tests also fail on the reports' own words.
function(psx_fail_on_sanitizer_reports)
  get_property(tests DIRECTORY PROPERTY TESTS)
  if(tests AND (PSX_SANITIZERS OR PSX_THREAD_SANITIZER))
    set_tests_properties(${tests} PROPERTIES FAIL_REGULAR_EXPRESSION
      "ERROR: AddressSanitizer|ERROR: LeakSanitizer|runtime error:|WARNING: ThreadSanitizer")
  endif()
endfunction()

# The interpreter of the tests' and studies' Python checks (Debian's, with python3-matplotlib).
set(PSX_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with matplotlib (python3-matplotlib)")

# Where scripts/setup unpacked CGAL's sample data (data/meshes, data/points_3).
set(PSX_DATA_DIR "${CMAKE_BINARY_DIR}/data" CACHE PATH "CGAL sample data folder")

# Precompiled CGAL/Eigen headers, built once by a host target and reused by every program of the
# project (CGAL headers dominate the build time).
add_library(psx_pch INTERFACE)
target_link_libraries(psx_pch INTERFACE CGAL::Point_set_processing_ext_MIP)
target_compile_definitions(psx_pch INTERFACE PSX_DATA_DIR="${PSX_DATA_DIR}")
add_executable(psx_pch_host cmake/pch_host.cpp)
target_link_libraries(psx_pch_host PRIVATE psx_pch)
target_precompile_headers(psx_pch_host PRIVATE
  <CGAL/Exact_predicates_inexact_constructions_kernel.h> <CGAL/Point_set_3.h>
  <CGAL/Point_set_3/IO.h> <CGAL/Kd_tree.h> <CGAL/Orthogonal_k_neighbor_search.h>
  <CGAL/Search_traits_adapter.h> <CGAL/Surface_mesh.h> <CGAL/pca_estimate_normals.h>
  <CGAL/mst_orient_normals.h> <Eigen/Dense> <vector> <algorithm> <functional>)

function(psx_add_executable name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE psx_pch)
  target_precompile_headers(${name} REUSE_FROM psx_pch_host)
endfunction()

if(PSX_BUILD_BENCHMARKS OR PSX_BUILD_APPS)
  add_subdirectory(studies)
endif()
if(PSX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test/Point_set_processing_ext)
endif()
if(PSX_BUILD_EXAMPLES)
  add_subdirectory(examples/Point_set_processing_ext)
endif()
if(PSX_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Point_set_processing_ext)
endif()
if(PSX_BUILD_APPS)
  add_subdirectory(apps/psx)
endif()
if(PSX_BUILD_DOC)
  add_subdirectory(doc/Point_set_processing_ext)
endif()
if(PSX_BUILD_PYTHON)
  # For PSX_PYTHON (Debian's interpreter, with numpy), not whichever python3 comes first on PATH.
  set(PYTHON_EXECUTABLE ${PSX_PYTHON})
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND)
    add_subdirectory(python)
  else()
    message(STATUS "pybind11 not found (Debian: pybind11-dev): no Python module")
  endif()
endif()

# --- install + CMake package config ------------------------------------------------------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Point_set_processing_ext EXPORT CGAL_Point_set_processing_extTargets)
set(psx_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/CGAL_Point_set_processing_ext)
install(EXPORT CGAL_Point_set_processing_extTargets NAMESPACE CGAL:: DESTINATION ${psx_cmake_dir})
configure_package_config_file(cmake/CGAL_Point_set_processing_extConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/CGAL_Point_set_processing_extConfig.cmake
  INSTALL_DESTINATION ${psx_cmake_dir})
write_basic_package_version_file(
  ${CMAKE_CURRENT_BINARY_DIR}/CGAL_Point_set_processing_extConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/CGAL_Point_set_processing_extConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/CGAL_Point_set_processing_extConfigVersion.cmake
        DESTINATION ${psx_cmake_dir})
