# `cmake --build build --target doc`: the Doxygen HTML reference and user manual.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(PSX_DOC_OUTPUT ${CMAKE_CURRENT_BINARY_DIR})
  configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(doc
    COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "Doxygen: ${CMAKE_CURRENT_BINARY_DIR}/html/index.html"
    VERBATIM)
  if(PSX_BUILD_TESTS)
    # The documentation builds without a single warning (WARN_AS_ERROR = FAIL_ON_WARNINGS).
    add_test(NAME doc_builds_without_warnings
             COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(doc_builds_without_warnings PROPERTIES FIXTURES_SETUP doc_html)
    # No page needs horizontal scrolling at 1,100 pixels: figures scale to the text column
    # (psx_manual.css). Headless Chromium from Debian (scripts/setup installs it).
    add_test(NAME doc_pages_fit_the_column
             COMMAND ${PSX_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_page_widths.py ${CMAKE_CURRENT_BINARY_DIR}/html)
    set_tests_properties(doc_pages_fit_the_column PROPERTIES FIXTURES_REQUIRED doc_html)
  endif()
endif()

psx_fail_on_sanitizer_reports()
