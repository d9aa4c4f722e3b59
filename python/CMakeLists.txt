# The Python module point_set_processing_ext (import as psx): a package folder in
# ${CMAKE_BINARY_DIR}/python holding the compiled _core and the Python files, importable with
# PYTHONPATH=build/python, for the interpreter PSX_PYTHON (Debian's, which has numpy).
pybind11_add_module(psx_python_core MODULE module.cpp neighborhoods.cpp normals.cpp estimation.cpp mls.cpp denoising.cpp
                    vsa.cpp metrics.cpp reference_timing.cpp)
set_target_properties(psx_python_core PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/python/point_set_processing_ext")
target_link_libraries(psx_python_core PRIVATE CGAL::Point_set_processing_ext_MIP) # PolyFit with CBC or GLPK
target_compile_definitions(psx_python_core PRIVATE PSX_VERSION_STRING="${PROJECT_VERSION}")

# The pure-Python parts, copied next to _core whenever they change.
set(psx_python_sources point_set_processing_ext/__init__.py point_set_processing_ext/ply.py
                       point_set_processing_ext/tiled.py psx.py)
foreach(source IN LISTS psx_python_sources)
  configure_file(${source} "${CMAKE_BINARY_DIR}/python/${source}" COPYONLY)
endforeach()

if(PSX_BUILD_TESTS)
  # The same run scripts/test makes, for ctest users.
  add_test(NAME python_tests
           COMMAND ${PSX_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_tests PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PSX_BINARY_DIR=${CMAKE_BINARY_DIR}")
  # The Python example, with Open3D and matplotlib (scripts/setup installs both).
  add_test(NAME python_example_compare_normals
           COMMAND ${PSX_PYTHON} ${PROJECT_SOURCE_DIR}/examples/python/compare_normals.py
                   --output ${CMAKE_CURRENT_BINARY_DIR}/compare_normals.png)
  set_tests_properties(python_example_compare_normals PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
                       PASS_REGULAR_EXPRESSION "wrote .*compare_normals.png")
endif()

# Installed next to the headers' package: <prefix>/lib/pythonX.Y/dist-packages, where Debian's
# interpreter looks for a /usr/local prefix (set PSX_PYTHON_INSTALL_DIR for another layout).
execute_process(COMMAND ${PSX_PYTHON} -c "import sys; print('%d.%d' % sys.version_info[:2])"
                OUTPUT_VARIABLE psx_python_version OUTPUT_STRIP_TRAILING_WHITESPACE)
set(PSX_PYTHON_INSTALL_DIR "lib/python${psx_python_version}/dist-packages" CACHE PATH
    "Where cmake --install puts the Python module, relative to the prefix")
install(TARGETS psx_python_core LIBRARY DESTINATION ${PSX_PYTHON_INSTALL_DIR}/point_set_processing_ext)
install(FILES point_set_processing_ext/__init__.py point_set_processing_ext/ply.py point_set_processing_ext/tiled.py
        DESTINATION ${PSX_PYTHON_INSTALL_DIR}/point_set_processing_ext)
install(FILES psx.py DESTINATION ${PSX_PYTHON_INSTALL_DIR})

if(PSX_BUILD_TESTS)
  # cmake --install into a scratch prefix, then `import psx` from there alone.
  add_test(NAME python_module_installs
           COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${CMAKE_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
                   -DPSX_PYTHON=${PSX_PYTHON} -DMODULE_DIR=${PSX_PYTHON_INSTALL_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/install_check.cmake)
endif()
