vtk_module_add_module(Articulate::Views
  CLASSES
    vtkAnalysisFigureWriter
    vtkCoefficientCurvesView
    vtkManifoldInspector
    vtkMeshInspector
    vtkModelFigureWriter
    vtkSubstitutionGraphView
  NOWRAP_HEADERS
    ArticulateFigureFiles.h)
vtk_module_link(Articulate::Views PRIVATE Eigen3::Eigen)
# The OpenGL window and the 2D context are picked by VTK's object factories.
vtk_module_autoinit(TARGETS Views MODULES VTK::RenderingOpenGL2 VTK::RenderingContextOpenGL2 VTK::RenderingFreeType
  VTK::InteractionStyle)
