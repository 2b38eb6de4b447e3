vtk_add_test_cxx(ArticulateCameraCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestAravisCamera.cxx
  TestCaptureRecorder.cxx)
vtk_test_cxx_executable(ArticulateCameraCxxTests tests)
target_include_directories(ArticulateCameraCxxTests PRIVATE "${CMAKE_SOURCE_DIR}/Modules/Core/Testing/Cxx")
target_compile_definitions(ArticulateCameraCxxTests PRIVATE
  "ARTICULATE_SHARED_DATA_DIR=\"${ARTICULATE_SHARED_DATA_DIR}\""
  "ARTICULATE_TEST_OUTPUT_DIR=\"${CMAKE_CURRENT_BINARY_DIR}\""
  "ARTICULATE_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"")
# The GigE Vision fake camera listens on 127.0.0.1:3956: one test at a time.
set_tests_properties(Articulate::CameraCxx-TestAravisCamera PROPERTIES RESOURCE_LOCK gige-fake-camera)
