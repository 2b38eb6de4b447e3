vtk_add_test_cxx(ArticulateExportCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestAnimationVideo.cxx
  TestBlendshapeCurves.cxx
  TestGLTFAnimation.cxx
  TestMouthCues.cxx)
vtk_test_cxx_executable(ArticulateExportCxxTests tests)
articulate_rendering_tests(Articulate::ExportCxx-TestAnimationVideo)
target_include_directories(ArticulateExportCxxTests PRIVATE "${CMAKE_SOURCE_DIR}/Modules/Core/Testing/Cxx"
  "${CMAKE_SOURCE_DIR}/Modules/Model/Testing/Cxx")
target_compile_definitions(ArticulateExportCxxTests PRIVATE
  "ARTICULATE_SHARED_DATA_DIR=\"${ARTICULATE_SHARED_DATA_DIR}\""
  "ARTICULATE_TEST_OUTPUT_DIR=\"${CMAKE_CURRENT_BINARY_DIR}\"")

# Every .glb the test wrote passes the Khronos glTF validator: 0 errors, 0
# warnings. The validator comes from npm (Utilities/setup.sh installs it
# into the build folder); without node or it, the check is not added.
find_program(ARTICULATE_NODE node)
if (ARTICULATE_NODE AND EXISTS "${ARTICULATE_NODE_MODULES}/gltf-validator")
  add_test(NAME Export-GLTFValidator
    COMMAND "${ARTICULATE_NODE}" "${CMAKE_SOURCE_DIR}/Utilities/gltf/validate.js" "${ARTICULATE_NODE_MODULES}"
      "${CMAKE_CURRENT_BINARY_DIR}/TestGLTFAnimation.glb" "${CMAKE_CURRENT_BINARY_DIR}/TestGLTFModelOnly.glb"
      "${CMAKE_CURRENT_BINARY_DIR}/TestGLTFLarge.glb" "${CMAKE_CURRENT_BINARY_DIR}/TestGLTFAnimation-blink.glb")
  set_tests_properties(Export-GLTFValidator PROPERTIES DEPENDS Articulate::ExportCxx-TestGLTFAnimation
    FIXTURES_REQUIRED ExportGLTFFiles)
  set_tests_properties(Articulate::ExportCxx-TestGLTFAnimation PROPERTIES FIXTURES_SETUP ExportGLTFFiles)
else ()
  message(WARNING "The glTF validator is not installed (${ARTICULATE_NODE_MODULES}/gltf-validator): "
    "Export-GLTFValidator is not run; Utilities/setup.sh installs it")
endif ()
