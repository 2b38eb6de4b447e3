vtk_add_test_cxx(ArticulateSpeechCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestBeepSynchronization.cxx
  TestBoundaryRefinement.cxx
  TestFrameLabels.cxx
  TestSessionSyncFile.cxx
  TestSpeakerAdaptation.cxx
  TestSpeechAlignment.cxx
  TestSpeechAudio.cxx
  TestSpeechBadInput.cxx)
vtk_test_cxx_executable(ArticulateSpeechCxxTests tests)
target_compile_definitions(ArticulateSpeechCxxTests PRIVATE
  "ARTICULATE_SHARED_DATA_DIR=\"${ARTICULATE_SHARED_DATA_DIR}\""
  "ARTICULATE_TEST_OUTPUT_DIR=\"${CMAKE_CURRENT_BINARY_DIR}\"")
target_include_directories(ArticulateSpeechCxxTests PRIVATE "${CMAKE_SOURCE_DIR}/Modules/Core/Testing/Cxx")
