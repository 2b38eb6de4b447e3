vtk_module_add_module(Articulate::Model
  CLASSES
    vtkCoefficientTableReader
    vtkCoefficientTableWriter
    vtkCorpusModel
    vtkExpressionVectors
    vtkMeshSequenceWriter
    vtkModelProjection
    vtkModelReconstruction
    vtkMorphableModelReader
    vtkMorphableModelWriter
    vtkWeightedPCA
  SOURCES
    ExpressionVector.cxx
    MorphableModel.cxx
    MouthRegion.cxx
    PipelineShapeSource.cxx
    WeightedPCA.cxx
  NOWRAP_HEADERS
    CoefficientTableFormat.h
    ExpressionVector.h
    MorphableModel.h
    MouthRegion.h
    PipelineShapeSource.h
    WeightedPCA.h)
vtk_module_link(Articulate::Model PUBLIC Eigen3::Eigen)
vtk_module_definitions(Articulate::Model PRIVATE ARTICULATE_VERSION="${PROJECT_VERSION}")
