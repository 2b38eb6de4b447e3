vtk_module_add_module(Articulate::Registration
  CLASSES
    vtkCorrespondenceResampler
    vtkFlowWarp
    vtkMarkerTracker
    vtkMultistageFlow
    vtkOpticalFlow
  SOURCES
    vtkFlowMapArrays.cxx
    vtkMarkerTracking.cxx
    vtkMultistageFlowEstimation.cxx
    vtkOpticalFlowEstimation.cxx
  NOWRAP_HEADERS
    vtkFlowMapArrays.h
    vtkMarkerTracking.h
    vtkMultistageFlowEstimation.h
    vtkOpticalFlowEstimation.h)
vtk_module_link(Articulate::Registration PRIVATE Eigen3::Eigen)
