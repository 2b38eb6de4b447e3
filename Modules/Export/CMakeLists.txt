vtk_module_add_module(Articulate::Export
  CLASSES
    vtkAnimationExport
    vtkAnimationPageWriter
    vtkAnimationVideoWriter
    vtkBlendshapeCurveReader
    vtkBlendshapeCurveWriter
    vtkBlendshapeCurves
    vtkGLTFAnimationReader
    vtkGLTFAnimationWriter
    vtkMouthCueReader
    vtkMouthCueWriter
  SOURCES
    BlendshapeCurves.cxx
    GLTFMorphAnimation.cxx
    MeshNormals.cxx
    MouthCues.cxx
    ProcessPipe.cxx
  NOWRAP_HEADERS
    BlendshapeCurves.h
    GLTFMorphAnimation.h
    MeshNormals.h
    MouthCues.h
    ProcessPipe.h)
vtk_module_link(Articulate::Export PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
vtk_module_definitions(Articulate::Export PRIVATE ARTICULATE_VERSION="${PROJECT_VERSION}"
  ARTICULATE_DEFAULT_THREE_DIR="${ARTICULATE_NODE_MODULES}/three")
# The OpenGL window is picked by VTK's object factories (the video's frames).
vtk_module_autoinit(TARGETS Export MODULES VTK::RenderingOpenGL2)
