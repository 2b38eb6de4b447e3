set(classes
  vtkCorpusCheck
  vtkCorpusDecoding
  vtkPhaseShiftReader
  vtkProjectorCoordinatePreview
  vtkRawScanReader
  vtkScanPointCloudWriter
  vtkScanSequenceReader
  vtkScanSequenceWriter
  vtkStructuredLightPatternSource)

vtk_module_add_module(Articulate::Acquisition
  CLASSES ${classes}
  SOURCES
    ImageFile.cxx
    ScanFrameFile.cxx
    StructuredLightDecoding.cxx
  NOWRAP_HEADERS
    ImageFile.h
    ScanFrameFile.h
    StructuredLightDecoding.h)
vtk_module_link(Articulate::Acquisition PRIVATE nlohmann_json::nlohmann_json)
# The decoder's pixel loops (sqrt, branch-free atan) vectorize only where sqrt
# need not set errno and both sides of a select may be computed (no FP traps).
set_source_files_properties(StructuredLightDecoding.cxx PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
