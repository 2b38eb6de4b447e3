find_package(flann REQUIRED)
find_package(Spectra REQUIRED)
# CHOLMOD (SuiteSparse) factorizes LLE's sparse matrix for the shift-invert
# eigensolver; Debian's libsuitesparse-dev has no CMake package.
find_path(ARTICULATE_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(ARTICULATE_CHOLMOD_LIBRARY cholmod REQUIRED)
vtk_module_add_module(Articulate::Analysis
  CLASSES
    vtkCorpusAnalysis
    vtkDelimitedTableReader
    vtkDelimitedTableWriter
    vtkHomogeneousSubsampler
    vtkLipTrajectories
    vtkLLEEmbedding
    vtkSubstitutionGraph
    vtkSubstitutionGraphWriter
    vtkVisemeGroupingComparison
    vtkVisemeStarAnalysis
  SOURCES
    AnalysisTables.cxx
    HomogeneousSubsampling.cxx
    LipTrajectories.cxx
    LocallyLinearEmbedding.cxx
    StarAnalysis.cxx
    VisemeSubstitution.cxx
  NOWRAP_HEADERS
    AnalysisTables.h
    HomogeneousSubsampling.h
    LipTrajectories.h
    LocallyLinearEmbedding.h
    StarAnalysis.h
    VisemeSubstitution.h)
vtk_module_link(Articulate::Analysis PUBLIC Eigen3::Eigen PRIVATE flann::flann_cpp Spectra::Spectra "${ARTICULATE_CHOLMOD_LIBRARY}")
vtk_module_include(Articulate::Analysis PRIVATE "${ARTICULATE_CHOLMOD_INCLUDE_DIR}")
vtk_module_definitions(Articulate::Analysis PRIVATE ARTICULATE_VERSION="${PROJECT_VERSION}")
