# The parsers' fuzz targets; their corpora replay as tests in every build.
add_subdirectory(Fuzzing)

if (ARTICULATE_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if (benchmark_FOUND)
    add_subdirectory(Benchmarks)
  else ()
    message(STATUS "Google Benchmark not found: Testing/Benchmarks not built")
  endif ()
endif ()

# The installed toolkit: find_package(Articulate COMPONENTS ...) from another
# project and the Python package from a moved prefix (Testing/Install).
if (ARTICULATE_WRAP_PYTHON)
  add_test(NAME Install-Package
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/Install/run.sh" "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/Install")
  # It builds a project of its own: let it have a core to itself.
  # It plays the .glb the Export test wrote in the page it writes.
  set_tests_properties(Install-Package PROPERTIES PROCESSORS 1 TIMEOUT 600 FIXTURES_REQUIRED ExportGLTFFiles)
endif ()

# The Debian package (cpack -G DEB), unpacked into a temporary root and run.
if (ARTICULATE_WRAP_PYTHON)
  find_program(ARTICULATE_DPKG dpkg)
  if (ARTICULATE_DPKG)
    add_test(NAME Install-DebianPackage
      COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/Install/deb.sh" "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/DebianPackage")
    set_tests_properties(Install-DebianPackage PROPERTIES PROCESSORS 1 TIMEOUT 900)
  endif ()
endif ()

# ParaView 5.11 (Debian's) opens and renders every kind of file the toolkit
# writes, and loads our plugin, whose filters give the toolkit's results
# (Testing/ParaView); both skip where ParaView is not installed. Its SDK
# (python3-paraview among it) and the plugin's build are the folders
# Utilities/setup.sh makes.
set(ARTICULATE_PARAVIEW_PYTHON "${CMAKE_BINARY_DIR}/paraview-sdk/usr/lib/python3/dist-packages")
add_test(NAME ParaView-OpenFiles
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/ParaView/run.sh" "$<TARGET_FILE:articulate>"
    "${ARTICULATE_PARAVIEW_PYTHON}" "${CMAKE_CURRENT_BINARY_DIR}/ParaView")
set_tests_properties(ParaView-OpenFiles PROPERTIES SKIP_RETURN_CODE 125 TIMEOUT 600)
if (ARTICULATE_WRAP_PYTHON)
  add_test(NAME ParaView-Plugin
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/ParaView/run_plugin.sh" "$<TARGET_FILE:articulate>" "${Python3_EXECUTABLE}"
      "${ARTICULATE_PYTHONPATH}" "${ARTICULATE_PARAVIEW_PYTHON}"
      "${CMAKE_BINARY_DIR}/paraview-plugin/lib/Articulate/Articulate.so" "${CMAKE_CURRENT_BINARY_DIR}/ParaViewPlugin")
  set_tests_properties(ParaView-Plugin PROPERTIES SKIP_RETURN_CODE 125 TIMEOUT 600)
endif ()
