set(classes
  vtkCorpusCheck
  vtkCorpusDecoding
  vtkPhaseShiftReader
  vtkProjectorCoordinatePreview
  vtkRawScanReader
  vtkScanPointCloudWriter
  vtkScanSequenceReader
  vtkScanSequenceWriter
  vtkScannerCalibrator
  vtkStructuredLightPatternSource)

vtk_module_add_module(Articulate::Acquisition
  CLASSES ${classes}
  SOURCES
    ImageFile.cxx
    ProjectorPreviewFile.cxx
    ScanFrameFile.cxx
    ScannerCalibrationFit.cxx
    StructuredLightDecoding.cxx
  NOWRAP_HEADERS
    ImageFile.h
    ProjectorPreviewFile.h
    ScanFrameFile.h
    ScannerCalibrationFit.h
    StructuredLightDecoding.h)
vtk_module_link(Articulate::Acquisition PRIVATE nlohmann_json::nlohmann_json)
# OpenCV's calib3d and aruco for the scanner calibration (Debian's
# libopencv-dev and libopencv-contrib-dev). Its CMake package would pull
# opencv_viz's VTK targets into ours: the headers and these libraries are
# all the calibration needs.
find_path(ARTICULATE_OPENCV_INCLUDE_DIR opencv2/calib3d.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach (library IN ITEMS aruco calib3d imgproc core)
  find_library(ARTICULATE_OPENCV_${library}_LIBRARY opencv_${library} REQUIRED)
  vtk_module_link(Articulate::Acquisition PRIVATE "${ARTICULATE_OPENCV_${library}_LIBRARY}")
endforeach ()
vtk_module_include(Articulate::Acquisition PRIVATE "${ARTICULATE_OPENCV_INCLUDE_DIR}")
# The decoder's pixel loops (sqrt, branch-free atan) vectorize only where sqrt
# need not set errno and both sides of a select may be computed (no FP traps).
set_source_files_properties(StructuredLightDecoding.cxx PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
