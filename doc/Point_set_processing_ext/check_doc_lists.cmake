# Checks that the manual's main page lists what the package has (issue 8 §3):
# - every example program (examples/Point_set_processing_ext/*.cpp) as an \example and in the
#   examples' CMakeLists.txt, where each is built and run as a test;
# - every named parameter of parameters_interface.h in the named-parameter table.
#   cmake -DSOURCE=<project source dir> -P check_doc_lists.cmake
file(READ ${SOURCE}/doc/Point_set_processing_ext/main_page.md page)
file(READ ${SOURCE}/examples/Point_set_processing_ext/CMakeLists.txt examples_cmake)
file(GLOB examples RELATIVE ${SOURCE}/examples/Point_set_processing_ext ${SOURCE}/examples/Point_set_processing_ext/*.cpp)
set(missing "")
foreach(example ${examples})
  # Whole names only: neighborhoods_example must not be found inside
  # shape_aware_neighborhoods_example.
  string(REGEX REPLACE "\\.cpp$" "" target ${example})
  string(REGEX MATCH "\\\\example ${target}\\.cpp[ \t\r\n]" listed "${page}\n")
  string(REGEX MATCH "(^|[^A-Za-z0-9_])${target}([^A-Za-z0-9_]|$)" built "${examples_cmake}")
  if(NOT listed)
    string(APPEND missing "example ${example} is not listed (\\example) in main_page.md\n")
  endif()
  if(NOT built)
    string(APPEND missing "example ${example} is not built by examples/Point_set_processing_ext/CMakeLists.txt\n")
  endif()
endforeach()
file(STRINGS ${SOURCE}/include/CGAL/Point_set_processing_ext/internal/parameters_interface.h declarations
     REGEX "^PSX_add_named_parameter")
foreach(declaration ${declarations})
  string(REGEX REPLACE "^PSX_add_named_parameter\\([a-z_]+, [a-z_]+, ([a-z_]+)\\).*" "\\1" name "${declaration}")
  string(REGEX MATCH "\n\\|[^\n]*`${name}`[^\n]*\\|" row "${page}")
  if(NOT row)
    string(APPEND missing "named parameter ${name} is not in the table of main_page.md\n")
  endif()
endforeach()
list(LENGTH examples nb_examples)
list(LENGTH declarations nb_parameters)
if(missing)
  message(FATAL_ERROR "${missing}")
endif()
message(STATUS "${nb_examples} examples listed and built, ${nb_parameters} named parameters in the table")
