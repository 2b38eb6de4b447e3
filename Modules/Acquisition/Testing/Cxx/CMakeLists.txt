vtk_add_test_cxx(ArticulateAcquisitionCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestFringeOrderConfirmation.cxx
  TestPatternSchedule.cxx
  TestPhaseShiftDecoding.cxx
  TestPhaseShiftRealCapture.cxx
  TestPhaseUnwrapping.cxx
  TestScanExport.cxx
  TestScanSequence.cxx
  TestScanSequenceSafety.cxx
  TestScannerCalibration.cxx
  TestSpatialUnwrapping.cxx
  TestTriangulation.cxx)
vtk_test_cxx_executable(ArticulateAcquisitionCxxTests tests)
target_include_directories(ArticulateAcquisitionCxxTests PRIVATE "${CMAKE_SOURCE_DIR}/Modules/Core/Testing/Cxx")
target_compile_definitions(ArticulateAcquisitionCxxTests PRIVATE
  "ARTICULATE_SHARED_DATA_DIR=\"${ARTICULATE_SHARED_DATA_DIR}\""
  "ARTICULATE_TEST_OUTPUT_DIR=\"${CMAKE_CURRENT_BINARY_DIR}\""
  "ARTICULATE_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"")

# PCL reads our .pcd files back. Its CMake package would find VTK again with
# every component; the headers and two libraries are all the test needs.
find_path(ARTICULATE_PCL_INCLUDE_DIR pcl/io/pcd_io.h PATH_SUFFIXES pcl-1.13)
find_library(ARTICULATE_PCL_IO_LIBRARY pcl_io)
find_library(ARTICULATE_PCL_COMMON_LIBRARY pcl_common)
if (ARTICULATE_PCL_INCLUDE_DIR AND ARTICULATE_PCL_IO_LIBRARY AND ARTICULATE_PCL_COMMON_LIBRARY)
  target_include_directories(ArticulateAcquisitionCxxTests PRIVATE "${ARTICULATE_PCL_INCLUDE_DIR}")
  target_link_libraries(ArticulateAcquisitionCxxTests PRIVATE
    "${ARTICULATE_PCL_IO_LIBRARY}" "${ARTICULATE_PCL_COMMON_LIBRARY}" Eigen3::Eigen)
  target_compile_definitions(ArticulateAcquisitionCxxTests PRIVATE ARTICULATE_HAVE_PCL=1)
else ()
  message(STATUS "PCL headers or libraries not found: TestScanExport does not read .pcd files back with PCL")
  target_compile_definitions(ArticulateAcquisitionCxxTests PRIVATE ARTICULATE_HAVE_PCL=0)
endif ()
