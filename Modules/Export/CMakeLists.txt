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
    MouthCues.cxx
  NOWRAP_HEADERS
    BlendshapeCurves.h
    GLTFMorphAnimation.h
    MouthCues.h)
vtk_module_link(Articulate::Export PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
vtk_module_definitions(Articulate::Export PRIVATE ARTICULATE_VERSION="${PROJECT_VERSION}"
  ARTICULATE_DEFAULT_THREE_DIR="${ARTICULATE_NODE_MODULES}/three"
  ARTICULATE_INSTALLED_THREE_DIR="${CMAKE_INSTALL_DATADIR}/articulate/three")
vtk_module_link(Articulate::Export PRIVATE ${CMAKE_DL_LIBS})
# The installed page writer takes three.js from the prefix (share/articulate/three):
# the modules the page inlines, with three's license.
if (EXISTS "${ARTICULATE_NODE_MODULES}/three/package.json")
  set(three "${ARTICULATE_NODE_MODULES}/three")
  install(FILES "${three}/package.json" "${three}/LICENSE" DESTINATION "${CMAKE_INSTALL_DATADIR}/articulate/three")
  install(FILES "${three}/build/three.module.js" "${three}/build/three.core.js"
    DESTINATION "${CMAKE_INSTALL_DATADIR}/articulate/three/build")
  install(DIRECTORY "${three}/examples/jsm/loaders" "${three}/examples/jsm/utils"
    DESTINATION "${CMAKE_INSTALL_DATADIR}/articulate/three/examples/jsm")
endif ()
# The OpenGL window is picked by VTK's object factories (the video's frames).
vtk_module_autoinit(TARGETS Export MODULES VTK::RenderingOpenGL2)
