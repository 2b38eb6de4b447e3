set(classes
  vtkCylindricalProjection
  vtkHoleFillFilter
  vtkMouthCavityFilter
  vtkRigidHeadAlignment
  vtkStripeSmoothingFilter)

vtk_module_add_module(Articulate::Preprocessing
  CLASSES ${classes}
  SOURCES
    vtkScanFrameArrays.cxx
    vtkScanPreprocessing.cxx
  NOWRAP_HEADERS
    vtkScanFrameArrays.h
    vtkScanPreprocessing.h)
vtk_module_link(Articulate::Preprocessing PRIVATE Eigen3::Eigen)
# The pixel loops vectorize only where both sides of a select may be computed.
set_source_files_properties(vtkScanPreprocessing.cxx PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
