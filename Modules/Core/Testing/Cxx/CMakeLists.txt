vtk_add_test_cxx(ArticulateCoreCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestPhonemeInventory.cxx
  TestPhonemeSegmentFormats.cxx
  TestPhonemeSegmentRealFiles.cxx
  TestPhonemeSegmentMalformed.cxx
  TestCorpusManifest.cxx)
vtk_test_cxx_executable(ArticulateCoreCxxTests tests)
target_compile_definitions(ArticulateCoreCxxTests PRIVATE
  "ARTICULATE_SHARED_DATA_DIR=\"${ARTICULATE_SHARED_DATA_DIR}\""
  "ARTICULATE_TEST_OUTPUT_DIR=\"${CMAKE_CURRENT_BINARY_DIR}\"")
