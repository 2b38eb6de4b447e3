vtk_add_test_cxx(ArticulateRegistrationCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestCombinedFlow.cxx
  TestFlowFilters.cxx
  TestMultistageFlow.cxx
  TestMultistageFlowFilter.cxx
  TestOpticalFlow.cxx
  TestRegistrationQuality.cxx
  TestRegisteredMeshReader.cxx
  TestTrajectorySubspace.cxx)
vtk_test_cxx_executable(ArticulateRegistrationCxxTests tests)
target_include_directories(ArticulateRegistrationCxxTests PRIVATE "${CMAKE_SOURCE_DIR}/Modules/Core/Testing/Cxx")
target_compile_definitions(ArticulateRegistrationCxxTests PRIVATE
  "ARTICULATE_SHARED_DATA_DIR=\"${ARTICULATE_SHARED_DATA_DIR}\""
  "ARTICULATE_TEST_OUTPUT_DIR=\"${CMAKE_CURRENT_BINARY_DIR}\""
  "ARTICULATE_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"")
target_link_libraries(ArticulateRegistrationCxxTests PRIVATE Eigen3::Eigen)
