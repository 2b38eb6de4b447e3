vtk_add_test_cxx(ArticulateCoreCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestPhonemeInventory.cxx
  TestPhonemeSegmentFormats.cxx
  TestPhonemeSegmentRealFiles.cxx
  TestPhonemeSegmentMalformed.cxx
  TestCorpusManifest.cxx
  TestCoreHelpers.cxx
  TestEyeSchedule.cxx
  TestCorpusLock.cxx
  TestOutputFolders.cxx
  TestPNGImages.cxx)
# Rendering: compared with Testing/Data/Baseline/<Test>.png; needs an X
# server (Utilities/setup.sh test runs ctest under xvfb-run).
vtk_add_test_cxx(ArticulateCoreCxxTests tests
  TestPhonemeTimelineRendering.cxx)
vtk_test_cxx_executable(ArticulateCoreCxxTests tests RENDERING_FACTORY)
articulate_rendering_tests(Articulate::CoreCxx-TestPhonemeTimelineRendering)
target_compile_definitions(ArticulateCoreCxxTests PRIVATE
  "ARTICULATE_SHARED_DATA_DIR=\"${ARTICULATE_SHARED_DATA_DIR}\""
  "ARTICULATE_TEST_OUTPUT_DIR=\"${CMAKE_CURRENT_BINARY_DIR}\"")
