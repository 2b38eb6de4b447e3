vtk_add_test_cxx(ArticulateSynthesisCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestSynthesisEvaluation.cxx
  TestTriphoneSynthesis.cxx)
vtk_test_cxx_executable(ArticulateSynthesisCxxTests tests)
target_include_directories(ArticulateSynthesisCxxTests PRIVATE "${CMAKE_SOURCE_DIR}/Modules/Core/Testing/Cxx")
target_compile_definitions(ArticulateSynthesisCxxTests PRIVATE
  "ARTICULATE_SHARED_DATA_DIR=\"${ARTICULATE_SHARED_DATA_DIR}\""
  "ARTICULATE_TEST_OUTPUT_DIR=\"${CMAKE_CURRENT_BINARY_DIR}\"")
