vtk_add_test_cxx(ArticulateAnalysisCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestLocallyLinearEmbedding.cxx
  TestVisemeCodes.cxx)
vtk_test_cxx_executable(ArticulateAnalysisCxxTests tests)
target_include_directories(ArticulateAnalysisCxxTests PRIVATE "${CMAKE_SOURCE_DIR}/Modules/Core/Testing/Cxx")
target_compile_definitions(ArticulateAnalysisCxxTests PRIVATE
  "ARTICULATE_SHARED_DATA_DIR=\"${ARTICULATE_SHARED_DATA_DIR}\""
  "ARTICULATE_TEST_OUTPUT_DIR=\"${CMAKE_CURRENT_BINARY_DIR}\""
  "ARTICULATE_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"")
