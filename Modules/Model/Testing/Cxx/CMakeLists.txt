vtk_add_test_cxx(ArticulateModelCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestEyelidMotion.cxx
  TestExpressionField.cxx
  TestIdentity.cxx
  TestModelPipeline.cxx
  TestSubdivisionSurface.cxx
  TestWeightedPCA.cxx)
vtk_test_cxx_executable(ArticulateModelCxxTests tests)
target_include_directories(ArticulateModelCxxTests PRIVATE "${CMAKE_SOURCE_DIR}/Modules/Core/Testing/Cxx")
target_compile_definitions(ArticulateModelCxxTests PRIVATE
  "ARTICULATE_SHARED_DATA_DIR=\"${ARTICULATE_SHARED_DATA_DIR}\""
  "ARTICULATE_TEST_OUTPUT_DIR=\"${CMAKE_CURRENT_BINARY_DIR}\""
  "ARTICULATE_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"")
