add_executable(articulate
  articulate.cxx
  ArticulateCommandLine.cxx
  ArticulateCoreCommands.cxx
  ArticulateProgress.cxx
  ArticulateAcquisitionCommands.cxx
  ArticulateCalibrateCommand.cxx
  ArticulateDecodeCommand.cxx
  ArticulateAnalysisCommands.cxx
  ArticulateExportCommands.cxx
  ArticulateIdentityCommands.cxx
  ArticulateLabelCommand.cxx
  ArticulateModelCommands.cxx
  ArticulateModelFiles.cxx
  ArticulatePreprocessingCommands.cxx
  ArticulateRegistrationCommands.cxx
  ArticulateSimulationCommands.cxx
  ArticulateSpeechCommands.cxx
  ArticulateSynthesisCommands.cxx
  ArticulateViewCommands.cxx)
target_link_libraries(articulate PRIVATE Articulate::Core Articulate::Acquisition Articulate::Preprocessing Articulate::Registration
  Articulate::Model Articulate::Analysis Articulate::Synthesis Articulate::Export Articulate::Views Articulate::Simulation Articulate::Speech VTK::IOImage VTK::IOXML VTK::ParallelCore VTK::ParallelMPI CLI11::CLI11)
target_compile_definitions(articulate PRIVATE
  ARTICULATE_VERSION="${PROJECT_VERSION}")
# articulate capture, where the Camera module is built (Aravis found).
if (TARGET Articulate::Camera)
  target_sources(articulate PRIVATE ArticulateCameraCommands.cxx)
  target_link_libraries(articulate PRIVATE Articulate::Camera VTK::RenderingCore VTK::RenderingOpenGL2
    VTK::InteractionStyle)
  vtk_module_autoinit(TARGETS articulate MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
  target_compile_definitions(articulate PRIVATE ARTICULATE_HAVE_CAMERA=1)
endif ()
install(TARGETS articulate RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

if (BUILD_TESTING)
  add_test(NAME articulate-CommandLine
    COMMAND "${ARTICULATE_TEST_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Testing/TestCommandLine.py"
      "$<TARGET_FILE:articulate>" "${CMAKE_CURRENT_BINARY_DIR}/Testing")
  if (TARGET Articulate::Camera)
    add_test(NAME articulate-CaptureCommand
      COMMAND "${ARTICULATE_TEST_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Testing/TestCaptureCommand.py"
        "$<TARGET_FILE:articulate>" "${CMAKE_CURRENT_BINARY_DIR}/TestingCapture")
    set_tests_properties(articulate-CaptureCommand PROPERTIES RESOURCE_LOCK gige-fake-camera)
  endif ()
  add_test(NAME articulate-RegisterCommand
    COMMAND "${ARTICULATE_TEST_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Testing/TestRegisterCommand.py"
      "$<TARGET_FILE:articulate>" "${CMAKE_CURRENT_BINARY_DIR}/TestingRegister")
  add_test(NAME articulate-ModelCommand
    COMMAND "${ARTICULATE_TEST_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Testing/TestModelCommand.py"
      "$<TARGET_FILE:articulate>" "${CMAKE_CURRENT_BINARY_DIR}/TestingModel")
  set_tests_properties(articulate-ModelCommand PROPERTIES ENVIRONMENT "PYTHONPATH=${ARTICULATE_PYTHONPATH}")
  add_test(NAME articulate-AnalysisCommands
    COMMAND "${ARTICULATE_TEST_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Testing/TestAnalysisCommands.py"
      "$<TARGET_FILE:articulate>" "${CMAKE_CURRENT_BINARY_DIR}/TestingAnalysis")
  set_tests_properties(articulate-AnalysisCommands PROPERTIES
    ENVIRONMENT "PYTHONPATH=${ARTICULATE_PYTHONPATH};ARTICULATE_NODE_MODULES=${ARTICULATE_NODE_MODULES}")
  add_test(NAME articulate-IdentityCommands
    COMMAND "${ARTICULATE_TEST_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Testing/TestIdentityCommands.py"
      "$<TARGET_FILE:articulate>" "${CMAKE_CURRENT_BINARY_DIR}/TestingIdentity")
  set_tests_properties(articulate-IdentityCommands PROPERTIES ENVIRONMENT "PYTHONPATH=${ARTICULATE_PYTHONPATH}")
  add_test(NAME articulate-Reliability
    COMMAND "${ARTICULATE_TEST_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Testing/TestReliability.py"
      "$<TARGET_FILE:articulate>" "${CMAKE_CURRENT_BINARY_DIR}/TestingReliability")
  add_test(NAME articulate-SpeechCommands
    COMMAND "${ARTICULATE_TEST_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Testing/TestSpeechCommands.py"
      "$<TARGET_FILE:articulate>" "${CMAKE_CURRENT_BINARY_DIR}/TestingSpeech")
endif ()
