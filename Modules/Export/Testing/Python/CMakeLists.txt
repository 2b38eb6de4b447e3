articulate_add_python_tests(ArticulateExportPython TestAnimationPage)
if (TEST ArticulateExportPython-TestAnimationPage)
  # The page plays the .glb the C++ test wrote.
  set_tests_properties(ArticulateExportPython-TestAnimationPage PROPERTIES
    FIXTURES_REQUIRED ExportGLTFFiles
    ENVIRONMENT "PYTHONPATH=${ARTICULATE_PYTHONPATH};ARTICULATE_TEST_OUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR};ARTICULATE_GLTF_DIR=${CMAKE_CURRENT_BINARY_DIR}/../Cxx")
endif ()
