vtk_module_add_module(Articulate::Export
  CLASSES
    vtkGLTFAnimationReader
    vtkGLTFAnimationWriter
  SOURCES
    GLTFMorphAnimation.cxx
    MeshNormals.cxx
  NOWRAP_HEADERS
    GLTFMorphAnimation.h
    MeshNormals.h)
vtk_module_link(Articulate::Export PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
vtk_module_definitions(Articulate::Export PRIVATE ARTICULATE_VERSION="${PROJECT_VERSION}")
