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
  endif()
endif()

psx_fail_on_sanitizer_reports()
