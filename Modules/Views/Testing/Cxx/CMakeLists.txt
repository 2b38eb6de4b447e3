vtk_add_test_cxx(ArticulateViewsCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestAnalysisFigures.cxx
  TestModelFigures.cxx)
# Rendering against Testing/Data/Baseline/<Test>.png (under Xvfb).
vtk_add_test_cxx(ArticulateViewsCxxTests tests
  TestCoefficientCurvesView.cxx
  TestManifoldInspector.cxx
  TestMeshInspector.cxx
  TestSubstitutionGraphView.cxx)
vtk_test_cxx_executable(ArticulateViewsCxxTests tests RENDERING_FACTORY)
articulate_rendering_tests(Articulate::ViewsCxx-TestAnalysisFigures Articulate::ViewsCxx-TestModelFigures
  Articulate::ViewsCxx-TestCoefficientCurvesView Articulate::ViewsCxx-TestManifoldInspector
  Articulate::ViewsCxx-TestMeshInspector Articulate::ViewsCxx-TestSubstitutionGraphView)
target_include_directories(ArticulateViewsCxxTests PRIVATE "${CMAKE_SOURCE_DIR}/Modules/Core/Testing/Cxx"
  "${CMAKE_SOURCE_DIR}/Modules/Model/Testing/Cxx")
target_compile_definitions(ArticulateViewsCxxTests PRIVATE
  "ARTICULATE_SHARED_DATA_DIR=\"${ARTICULATE_SHARED_DATA_DIR}\""
  "ARTICULATE_TEST_OUTPUT_DIR=\"${CMAKE_CURRENT_BINARY_DIR}\"")
