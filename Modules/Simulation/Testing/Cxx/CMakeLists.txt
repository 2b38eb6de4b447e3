vtk_add_test_cxx(ArticulateSimulationCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestActorAppearance.cxx
  TestCoarticulation.cxx
  TestCorpusSentences.cxx
  TestVirtualActorMouth.cxx
  TestVirtualScanner.cxx
  TestSessionSimulator.cxx
  TestUserFaceMesh.cxx)
vtk_test_cxx_executable(ArticulateSimulationCxxTests tests)
target_include_directories(ArticulateSimulationCxxTests PRIVATE "${CMAKE_SOURCE_DIR}/Modules/Core/Testing/Cxx")
target_compile_definitions(ArticulateSimulationCxxTests PRIVATE
  "ARTICULATE_SHARED_DATA_DIR=\"${ARTICULATE_SHARED_DATA_DIR}\""
  "ARTICULATE_TEST_OUTPUT_DIR=\"${CMAKE_CURRENT_BINARY_DIR}\""
  "ARTICULATE_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"")
