vtk_module_add_module(Articulate::Export
  CLASSES
    vtkGLTFAnimationReader
    vtkGLTFAnimationWriter
    vtkMouthCueReader
    vtkMouthCueWriter
  SOURCES
    GLTFMorphAnimation.cxx
    MeshNormals.cxx
    MouthCues.cxx
  NOWRAP_HEADERS
    GLTFMorphAnimation.h
    MeshNormals.h
    MouthCues.h)
vtk_module_link(Articulate::Export PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
vtk_module_definitions(Articulate::Export PRIVATE ARTICULATE_VERSION="${PROJECT_VERSION}")
