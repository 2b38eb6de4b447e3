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
# writes (Testing/ParaView); skips where ParaView is not installed.
add_test(NAME ParaView-OpenFiles
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/ParaView/run.sh" "$<TARGET_FILE:articulate>"
    "${CMAKE_BINARY_DIR}/paraview-python/usr/lib/python3/dist-packages" "${CMAKE_CURRENT_BINARY_DIR}/ParaView")
set_tests_properties(ParaView-OpenFiles PROPERTIES SKIP_RETURN_CODE 125 TIMEOUT 600)
