vtk_module_add_module(Articulate::Registration
  CLASSES
    vtkFlowWarp
    vtkOpticalFlow
  SOURCES
    vtkFlowMapArrays.cxx
    vtkMultistageFlowEstimation.cxx
    vtkOpticalFlowEstimation.cxx
  NOWRAP_HEADERS
    vtkFlowMapArrays.h
    vtkMultistageFlowEstimation.h
    vtkOpticalFlowEstimation.h)
vtk_module_link(Articulate::Registration PRIVATE Eigen3::Eigen)
