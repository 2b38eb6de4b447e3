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
