vtk_add_test_cxx(ArticulatePreprocessingCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestCylindricalProjection.cxx
  TestMarkerMatching.cxx
  TestMarkerTracker.cxx
  TestMouthCavity.cxx
  TestPreprocessingKernels.cxx
  TestRigidHeadAlignment.cxx)
vtk_test_cxx_executable(ArticulatePreprocessingCxxTests tests)
target_include_directories(ArticulatePreprocessingCxxTests PRIVATE "${CMAKE_SOURCE_DIR}/Modules/Core/Testing/Cxx")
target_compile_definitions(ArticulatePreprocessingCxxTests PRIVATE
  "ARTICULATE_SHARED_DATA_DIR=\"${ARTICULATE_SHARED_DATA_DIR}\""
  "ARTICULATE_TEST_OUTPUT_DIR=\"${CMAKE_CURRENT_BINARY_DIR}\""
  "ARTICULATE_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"")
target_link_libraries(ArticulatePreprocessingCxxTests PRIVATE Eigen3::Eigen)
