cmake_minimum_required(VERSION 3.16)
# C as well as C++: VTK::ParallelMPI (used by later modules) needs the C compiler.
project(Articulate VERSION 0.1.0 LANGUAGES C CXX)

include("${CMAKE_CURRENT_SOURCE_DIR}/CMake/ArticulateBuildSettings.cmake")
option(ARTICULATE_WRAP_PYTHON "Build the Python package 'articulate'" ON)
option(BUILD_TESTING "Build the tests" ON)
option(ARTICULATE_BUILD_BENCHMARKS "Build Testing/Benchmarks (needs Google Benchmark)" ON)

# Memory and undefined-behaviour checks (Utilities/sanitize.sh runs the whole
# suite so built) and the libFuzzer targets of Testing/Fuzzing (clang;
# Utilities/fuzz.sh), which imply them. UBSan stops at the first report, so a
# test or a fuzzer sees it as a failure.
option(ARTICULATE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ARTICULATE_FUZZING "Build Testing/Fuzzing as libFuzzer programs (clang)" OFF)
if (ARTICULATE_SANITIZE OR ARTICULATE_FUZZING)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif ()
if (ARTICULATE_FUZZING)
  if (NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ARTICULATE_FUZZING needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif ()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif ()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
# Relocatable installs: executables find our libraries beside them.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# The VTK modules ours use (their vtk.module files name them); finding all
# of Debian's VTK would need every optional dependency (Qt, ...) installed.
set(ARTICULATE_VTK_COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMisc CommonSystem IOCore IOImage IOPLY IOXML IOXMLParser
  IOGeometry TestingCore TestingRendering RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation InteractionStyle ParallelCore ParallelMPI
  ChartsCore RenderingContext2D RenderingContextOpenGL2 ViewsContext2D ViewsCore ViewsInfovis InfovisCore InfovisLayout
  FiltersCore FiltersSources)
find_package(VTK 9.1 REQUIRED COMPONENTS ${ARTICULATE_VTK_COMPONENTS})
find_package(nlohmann_json 3 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)

# The real recordings shared by other people (never copied into the project);
# tests that read them skip with a message when the folder is absent.
set(ARTICULATE_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
  "Folder of the shared real recordings (faces, structured light, speech)")
get_filename_component(ARTICULATE_SHARED_DATA_DIR "${ARTICULATE_SHARED_DATA_DIR}" ABSOLUTE)

# The npm packages (Utilities/npm/package.json, installed by Utilities/setup.sh):
# three.js for the HTML player Export writes, the glTF validator for the tests.
set(ARTICULATE_NODE_MODULES "${CMAKE_BINARY_DIR}/npm/node_modules" CACHE PATH
  "node_modules holding gltf-validator and three (Utilities/setup.sh installs them)")

if (BUILD_TESTING)
  include(CTest)
  enable_testing()
  # Baseline images are plain files in the source tree, found by ExternalData.
  include(ExternalData)
  set(ExternalData_OBJECT_STORES "${CMAKE_BINARY_DIR}/ExternalData/Objects")
endif ()

if (ARTICULATE_WRAP_PYTHON)
  # Debian's VTK wrapping works with Debian's /usr/bin/python3 only: pass
  # -DPython3_EXECUTABLE=/usr/bin/python3 when another python3 comes first on PATH.
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  set(ARTICULATE_PYTHONPATH "${CMAKE_BINARY_DIR}/${VTK_PYTHONPATH}")
endif ()
# The interpreter the Python tests run with; in a sanitized build a wrapper
# that preloads the sanitizer runtimes (Utilities/python3-sanitized.in).
set(ARTICULATE_TEST_PYTHON "${Python3_EXECUTABLE}")
if (ARTICULATE_SANITIZE AND ARTICULATE_WRAP_PYTHON)
  foreach (runtime asan ubsan)
    execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=lib${runtime}.so
      OUTPUT_VARIABLE articulate_${runtime}_library OUTPUT_STRIP_TRAILING_WHITESPACE)
  endforeach ()
  set(ARTICULATE_TEST_PYTHON "${CMAKE_BINARY_DIR}/python3-sanitized")
  configure_file(Utilities/python3-sanitized.in "${ARTICULATE_TEST_PYTHON}" @ONLY
    FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
endif ()

# C++ tests that open a render window: in a sanitized build their leak check
# is off, since the OpenGL driver Mesa loads and unloads at exit leaves a few
# allocations (112-336 bytes) no stack can name. Memory errors and undefined
# behaviour still fail them. Called in the folder that adds the tests.
function (articulate_rendering_tests)
  if (ARTICULATE_SANITIZE)
    foreach (test IN LISTS ARGN)
      set_property(TEST "${test}" APPEND PROPERTY ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
    endforeach ()
  endif ()
endfunction ()

# Python tests of a module: Debian's VTK has no VTK::vtkpython target, so they
# run with the interpreter the wrapping was built for, on the build's package.
function (articulate_add_python_tests prefix)
  if (NOT ARTICULATE_WRAP_PYTHON)
    return ()
  endif ()
  foreach (test IN LISTS ARGN)
    add_test(NAME "${prefix}-${test}"
      COMMAND "${ARTICULATE_TEST_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/${test}.py")
    set_tests_properties("${prefix}-${test}" PROPERTIES
      ENVIRONMENT "PYTHONPATH=${ARTICULATE_PYTHONPATH};ARTICULATE_SHARED_DATA_DIR=${ARTICULATE_SHARED_DATA_DIR};ARTICULATE_TEST_OUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}"
      SKIP_RETURN_CODE 125)
  endforeach ()
endfunction ()

vtk_module_find_modules(articulate_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Modules")
# The Camera module is optional: built where Aravis 0.8 is found (and not
# switched off with -DARTICULATE_WITH_CAMERA=OFF, which also checks that
# everything else builds without it).
option(ARTICULATE_WITH_CAMERA "Build the Camera module where Aravis 0.8 is found" ON)
find_package(PkgConfig QUIET)
set(articulate_optional_modules)
if (PkgConfig_FOUND AND ARTICULATE_WITH_CAMERA)
  pkg_check_modules(ARTICULATE_HAVE_ARAVIS QUIET aravis-0.8)
endif ()
if (ARTICULATE_HAVE_ARAVIS_FOUND)
  list(APPEND articulate_optional_modules Articulate::Camera)
  message(STATUS "Aravis ${ARTICULATE_HAVE_ARAVIS_VERSION} found: building the Camera module")
else ()
  message(STATUS "The Camera module (articulate capture) is not built: Aravis 0.8 not found, or ARTICULATE_WITH_CAMERA is OFF")
endif ()
vtk_module_scan(
  MODULE_FILES      ${articulate_module_files}
  REQUEST_MODULES   Articulate::Core Articulate::Acquisition Articulate::Preprocessing Articulate::Registration Articulate::Model Articulate::Analysis Articulate::Synthesis Articulate::Export Articulate::Simulation Articulate::Speech Articulate::Views
                    ${articulate_optional_modules}
  PROVIDES_MODULES  articulate_modules
  ENABLE_TESTS      "${BUILD_TESTING}")

vtk_module_build(
  MODULES           ${articulate_modules}
  INSTALL_EXPORT    Articulate
  TEST_DATA_TARGET  ArticulateData
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/articulate"
  TEST_DIRECTORY_NAME "Testing"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/articulate"
  VERSION           "${PROJECT_VERSION}")

if (ARTICULATE_WRAP_PYTHON)
  vtk_module_wrap_python(
    MODULES             ${articulate_modules}
    PYTHON_PACKAGE      "articulate"
    MODULE_DESTINATION  "${VTK_PYTHONPATH}"
    BUILD_STATIC        OFF
    INSTALL_EXPORT      ArticulatePython
    TARGET              Articulate::Python
    CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/articulate")
  # The installed extension modules find our libraries three folders up
  # (lib/python3/dist-packages/articulate -> lib), from any prefix.
  foreach (module IN LISTS articulate_modules)
    string(REPLACE "::" "" library "${module}")
    if (TARGET "${library}Python")
      set_target_properties("${library}Python" PROPERTIES INSTALL_RPATH "$ORIGIN/../../..")
    endif ()
  endforeach ()
  # The wrapping makes one extension per module; the package's __init__.py,
  # written here (build tree) and installed beside them, imports them all.
  set(articulate_python_imports "")
  foreach (module IN LISTS articulate_modules)
    string(REPLACE "::" "" library "${module}")
    string(APPEND articulate_python_imports "from .${library} import *\n")
  endforeach ()
  configure_file(Utilities/python/__init__.py.in
    "${CMAKE_BINARY_DIR}/${VTK_PYTHONPATH}/articulate/__init__.py" @ONLY)
  install(FILES "${CMAKE_BINARY_DIR}/${VTK_PYTHONPATH}/articulate/__init__.py"
    DESTINATION "${VTK_PYTHONPATH}/articulate")
endif ()

# The CMake package: ArticulateConfig.cmake (components = modules) and its version file.
include(CMakePackageConfigHelpers)
set(ARTICULATE_MODULE_NAMES "")
foreach (module IN LISTS articulate_modules)
  string(REPLACE "Articulate::" "" name "${module}")
  list(APPEND ARTICULATE_MODULE_NAMES "${name}")
endforeach ()
string(REPLACE ";" " " ARTICULATE_MODULE_NAMES_TEXT "${ARTICULATE_MODULE_NAMES}")
configure_package_config_file(Utilities/cmake/ArticulateConfig.cmake.in
  "${CMAKE_BINARY_DIR}/ArticulateConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/articulate")
write_basic_package_version_file("${CMAKE_BINARY_DIR}/ArticulateConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/ArticulateConfig.cmake" "${CMAKE_BINARY_DIR}/ArticulateConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/articulate")

add_subdirectory(Applications)

# A Debian package (cpack -G DEB in the build folder): installed under /usr,
# its Depends from the libraries it links (dpkg-shlibdeps) and what it runs
# or imports without linking it.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME articulate)
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_CONTACT "The Articulate developers <articulate@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Learning-based 3D speech animation on VTK (Bargmann 2008): from structured-light scans to a speaking face")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Our own libraries are in the package: dpkg-shlibdeps finds them there.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
# Not linked, but needed: the Python bindings' VTK, the acoustic model, the video encoder.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3, python3-vtk9, pocketsphinx-en-us, ffmpeg")
include(CPack)

if (BUILD_TESTING)
  add_subdirectory(Testing)
  ExternalData_Add_Target(ArticulateData)
endif ()
