vtk_module_add_module(Articulate::Synthesis
  CLASSES
    vtkAnimationSource
    vtkCorpusTriphones
    vtkSynthesisEvaluation
    vtkTriphoneDatabase
    vtkTriphoneSynthesizer
    vtkUtteranceSynthesis
  SOURCES
    SynthesisEvaluation.cxx
    TriphoneDatabase.cxx
    TriphoneSynthesis.cxx
  NOWRAP_HEADERS
    SynthesisEvaluation.h
    TriphoneDatabase.h
    TriphoneSynthesis.h)
vtk_module_link(Articulate::Synthesis PUBLIC Eigen3::Eigen)
vtk_module_definitions(Articulate::Synthesis PRIVATE ARTICULATE_VERSION="${PROJECT_VERSION}")
