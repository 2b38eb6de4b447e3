set(classes
  vtkAravisCameraSource
  vtkCaptureRecorder)

vtk_module_add_module(Articulate::Camera
  CLASSES ${classes}
  SOURCES
    AravisCamera.cxx
    CaptureSessionFile.cxx
    FrameWriter.cxx
  NOWRAP_HEADERS
    AravisCamera.h
    CaptureSessionFile.h
    FrameWriter.h)
# Aravis 0.8 through pkg-config (the top level only requests this module
# where it is found).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ARTICULATE_ARAVIS REQUIRED IMPORTED_TARGET aravis-0.8)
vtk_module_link(Articulate::Camera PRIVATE PkgConfig::ARTICULATE_ARAVIS)
