vtk_encode_string(
  INPUT         "${CMAKE_SOURCE_DIR}/Data/articulation_targets.tsv"
  NAME          "ArticulateDataArticulationTargets"
  BINARY NUL_TERMINATE
  SOURCE_OUTPUT articulation_targets_source)
vtk_encode_string(
  INPUT         "${CMAKE_SOURCE_DIR}/Data/face_markers.tsv"
  NAME          "ArticulateDataFaceMarkers"
  BINARY NUL_TERMINATE
  SOURCE_OUTPUT face_markers_source)
vtk_encode_string(
  INPUT         "${CMAKE_SOURCE_DIR}/Data/corpus_sentences.tsv"
  NAME          "ArticulateDataCorpusSentences"
  BINARY NUL_TERMINATE
  SOURCE_OUTPUT corpus_sentences_source)

set(classes
  vtkCoarticulationFilter
  vtkCorpusSentences
  vtkLabelingAccuracy
  vtkParametricHeadSource
  vtkRegistrationAccuracy
  vtkScanAccuracy
  vtkSessionSimulator
  vtkSimulatedHeads
  vtkVirtualScanFrameSource)

vtk_module_add_module(Articulate::Simulation
  CLASSES ${classes}
  SOURCES
    CoarticulationModel.cxx
    FaceMesh.cxx
    FaceShape.cxx
    MeshRasterizer.cxx
    ParametricHead.cxx
    RegisteredVertexTruth.cxx
    TruthLipReference.cxx
    VirtualScanner.cxx
    "${articulation_targets_source}"
    "${corpus_sentences_source}"
    "${face_markers_source}"
  NOWRAP_HEADERS
    CoarticulationModel.h
    FaceMesh.h
    FaceShape.h
    MeshRasterizer.h
    ParametricHead.h
    RegisteredVertexTruth.h
    TruthLipReference.h
    VirtualScanner.h)
vtk_module_include(Articulate::Simulation PRIVATE "${CMAKE_CURRENT_BINARY_DIR}")
# Public: RegisteredVertexTruth.h gives Eigen matrices.
vtk_module_link(Articulate::Simulation PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
