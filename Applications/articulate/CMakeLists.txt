add_executable(articulate
  articulate.cxx
  ArticulateCommandLine.cxx
  ArticulateProgress.cxx
  ArticulateAcquisitionCommands.cxx
  ArticulatePreprocessingCommands.cxx
  ArticulateSimulationCommands.cxx
  ArticulateSpeechCommands.cxx)
target_link_libraries(articulate PRIVATE Articulate::Core Articulate::Acquisition Articulate::Preprocessing Articulate::Simulation
  Articulate::Speech VTK::IOImage VTK::IOXML CLI11::CLI11)
target_compile_definitions(articulate PRIVATE
  ARTICULATE_VERSION="${PROJECT_VERSION}")
install(TARGETS articulate RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

if (BUILD_TESTING)
  add_test(NAME articulate-CommandLine
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Testing/TestCommandLine.py"
      "$<TARGET_FILE:articulate>" "${CMAKE_CURRENT_BINARY_DIR}/Testing")
  add_test(NAME articulate-SpeechCommands
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Testing/TestSpeechCommands.py"
      "$<TARGET_FILE:articulate>" "${CMAKE_CURRENT_BINARY_DIR}/TestingSpeech")
endif ()
