# Installs the project into a scratch prefix and imports the Python module from there, with the
# build folder out of reach (PYTHONPATH is the installed dist-packages only).
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BINARY_DIR} --prefix ${WORK_DIR}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "install failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${WORK_DIR}/prefix/${MODULE_DIR}
                        ${PSX_PYTHON} -c
                        "import numpy, psx; n = psx.estimate_pca_normals(numpy.eye(3).repeat(4, 0) + numpy.arange(12.)[:, None] * 1e-3, k=3); assert n.shape == (12, 3); assert psx.__file__.startswith('${WORK_DIR}'), psx.__file__; print('imported', psx.__version__, 'from', psx.__file__)"
                WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "import psx from the installed module failed: ${rc}")
endif()
