# Debian's VTK has no VTK::vtkpython target: run the tests with the Python
# interpreter the wrapping was built for (Debian's /usr/bin/python3).
foreach (test IN ITEMS TestImportArticulate TestPhonemeSegmentsPython)
  add_test(NAME "ArticulateCorePython-${test}"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${test}.py")
  set_tests_properties("ArticulateCorePython-${test}" PROPERTIES
    ENVIRONMENT "PYTHONPATH=${ARTICULATE_PYTHONPATH};ARTICULATE_SHARED_DATA_DIR=${ARTICULATE_SHARED_DATA_DIR};ARTICULATE_TEST_OUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}"
    SKIP_RETURN_CODE 125)
endforeach ()
