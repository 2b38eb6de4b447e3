set(classes
  vtkPhaseShiftReader
  vtkRawScanReader
  vtkScanPointCloudWriter
  vtkScanSequenceReader
  vtkScanSequenceWriter
  vtkStructuredLightPatternSource)

vtk_module_add_module(Articulate::Acquisition
  CLASSES ${classes}
  SOURCES
    vtkStructuredLightDecoding.cxx
  NOWRAP_HEADERS
    vtkStructuredLightDecoding.h)
vtk_module_link(Articulate::Acquisition PRIVATE nlohmann_json::nlohmann_json)
