set(classes
  vtkHoleFillFilter
  vtkMouthCavityFilter
  vtkStripeSmoothingFilter)

vtk_module_add_module(Articulate::Preprocessing
  CLASSES ${classes}
  SOURCES
    vtkScanFrameArrays.cxx
    vtkScanPreprocessing.cxx
  NOWRAP_HEADERS
    vtkScanFrameArrays.h
    vtkScanPreprocessing.h)
# The pixel loops vectorize only where both sides of a select may be computed.
set_source_files_properties(vtkScanPreprocessing.cxx PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
