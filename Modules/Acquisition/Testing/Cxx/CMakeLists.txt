vtk_add_test_cxx(ArticulateAcquisitionCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestPatternSchedule.cxx
  TestPhaseShiftDecoding.cxx
  TestPhaseShiftRealCapture.cxx
  TestPhaseUnwrapping.cxx
  TestScanSequence.cxx
  TestTriangulation.cxx)
vtk_test_cxx_executable(ArticulateAcquisitionCxxTests tests)
target_include_directories(ArticulateAcquisitionCxxTests PRIVATE "${CMAKE_SOURCE_DIR}/Modules/Core/Testing/Cxx")
target_compile_definitions(ArticulateAcquisitionCxxTests PRIVATE
  "ARTICULATE_SHARED_DATA_DIR=\"${ARTICULATE_SHARED_DATA_DIR}\""
  "ARTICULATE_TEST_OUTPUT_DIR=\"${CMAKE_CURRENT_BINARY_DIR}\""
  "ARTICULATE_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"")
