# One executable per module's kernels, all run by Testing/Benchmarks/run.sh,
# which also runs the peers (in a venv) and prints the table with ratios.
add_executable(ArticulateBenchmarks
  BenchmarkCore.cxx)
target_link_libraries(ArticulateBenchmarks PRIVATE Articulate::Core benchmark::benchmark)

# The benchmark programs still run (smallest size, a few iterations): a check
# that they build and work, not a measurement.
add_test(NAME ArticulateBenchmarks-smoke
  COMMAND ArticulateBenchmarks --benchmark_min_time=0.001 --benchmark_filter=/1000$)

# Speech: a plain harness (accuracy and speed in one table), not Google Benchmark.
add_executable(ArticulateSpeechBenchmark BenchmarkSpeech.cxx)
target_link_libraries(ArticulateSpeechBenchmark PRIVATE Articulate::Speech Articulate::Core)

add_executable(ArticulateSimulationBenchmark BenchmarkSimulation.cxx)
target_link_libraries(ArticulateSimulationBenchmark PRIVATE Articulate::Simulation Articulate::Core VTK::IOXML)

add_executable(ArticulateAcquisitionBenchmark BenchmarkAcquisition.cxx)
target_link_libraries(ArticulateAcquisitionBenchmark PRIVATE
  Articulate::Acquisition Articulate::Simulation Articulate::Core VTK::CommonDataModel)
# The peer: OpenCV contrib's structured_light (Debian's libopencv-contrib-dev).
# Its CMake package would pull opencv_viz's VTK targets into ours (and fail on
# VTK::jsoncpp): the headers and two libraries are all the benchmark needs.
find_path(ARTICULATE_OPENCV_INCLUDE_DIR opencv2/structured_light.hpp PATH_SUFFIXES opencv4)
find_library(ARTICULATE_OPENCV_CORE_LIBRARY opencv_core)
find_library(ARTICULATE_OPENCV_STRUCTURED_LIGHT_LIBRARY opencv_structured_light)
if (ARTICULATE_OPENCV_INCLUDE_DIR AND ARTICULATE_OPENCV_CORE_LIBRARY AND ARTICULATE_OPENCV_STRUCTURED_LIGHT_LIBRARY)
  target_include_directories(ArticulateAcquisitionBenchmark PRIVATE "${ARTICULATE_OPENCV_INCLUDE_DIR}")
  target_link_libraries(ArticulateAcquisitionBenchmark PRIVATE
    "${ARTICULATE_OPENCV_STRUCTURED_LIGHT_LIBRARY}" "${ARTICULATE_OPENCV_CORE_LIBRARY}")
  target_compile_definitions(ArticulateAcquisitionBenchmark PRIVATE ARTICULATE_HAVE_OPENCV=1)
else ()
  message(STATUS "OpenCV structured_light not found: the Acquisition benchmark runs without its peer")
  target_compile_definitions(ArticulateAcquisitionBenchmark PRIVATE ARTICULATE_HAVE_OPENCV=0)
endif ()

add_executable(ArticulatePreprocessingBenchmark BenchmarkPreprocessing.cxx)
# The CGAL peer (header-only, Debian's libcgal-dev; its fairing needs Eigen).
find_path(ARTICULATE_CGAL_INCLUDE_DIR CGAL/Polygon_mesh_processing/triangulate_hole.h)
if (ARTICULATE_CGAL_INCLUDE_DIR)
  target_sources(ArticulatePreprocessingBenchmark PRIVATE PeerCGALHoleFilling.cxx)
  target_link_libraries(ArticulatePreprocessingBenchmark PRIVATE Eigen3::Eigen gmp mpfr)
  target_compile_definitions(ArticulatePreprocessingBenchmark PRIVATE ARTICULATE_HAVE_CGAL=1 CGAL_EIGEN3_ENABLED)
else ()
  target_compile_definitions(ArticulatePreprocessingBenchmark PRIVATE ARTICULATE_HAVE_CGAL=0)
endif ()
target_link_libraries(ArticulatePreprocessingBenchmark PRIVATE
  Articulate::Preprocessing Articulate::Acquisition Articulate::Simulation Articulate::Core VTK::CommonDataModel)
# The peer: OpenCV's cv::inpaint (photo module), found as above.
find_library(ARTICULATE_OPENCV_PHOTO_LIBRARY opencv_photo)
if (ARTICULATE_OPENCV_INCLUDE_DIR AND ARTICULATE_OPENCV_CORE_LIBRARY AND ARTICULATE_OPENCV_PHOTO_LIBRARY)
  target_include_directories(ArticulatePreprocessingBenchmark PRIVATE "${ARTICULATE_OPENCV_INCLUDE_DIR}")
  target_link_libraries(ArticulatePreprocessingBenchmark PRIVATE
    "${ARTICULATE_OPENCV_PHOTO_LIBRARY}" "${ARTICULATE_OPENCV_CORE_LIBRARY}")
  target_compile_definitions(ArticulatePreprocessingBenchmark PRIVATE ARTICULATE_HAVE_OPENCV=1)
else ()
  target_compile_definitions(ArticulatePreprocessingBenchmark PRIVATE ARTICULATE_HAVE_OPENCV=0)
endif ()

if (TARGET Articulate::Camera)
  add_executable(ArticulateCameraBenchmark BenchmarkCamera.cxx)
  target_link_libraries(ArticulateCameraBenchmark PRIVATE Articulate::Camera Articulate::Core)
endif ()

add_executable(ArticulateRegistrationBenchmark BenchmarkRegistration.cxx)
target_include_directories(ArticulateRegistrationBenchmark PRIVATE "${CMAKE_SOURCE_DIR}/Modules/Registration/Testing/Cxx")
target_link_libraries(ArticulateRegistrationBenchmark PRIVATE
  Articulate::Registration Articulate::Preprocessing Articulate::Simulation Articulate::Core VTK::CommonDataModel
  VTK::CommonTransforms VTK::IOImage Eigen3::Eigen)
# The peers: OpenCV's DIS and Farneback flows (video module), found as above.
find_library(ARTICULATE_OPENCV_VIDEO_LIBRARY opencv_video)
if (ARTICULATE_OPENCV_INCLUDE_DIR AND ARTICULATE_OPENCV_CORE_LIBRARY AND ARTICULATE_OPENCV_VIDEO_LIBRARY)
  target_include_directories(ArticulateRegistrationBenchmark PRIVATE "${ARTICULATE_OPENCV_INCLUDE_DIR}")
  target_link_libraries(ArticulateRegistrationBenchmark PRIVATE
    "${ARTICULATE_OPENCV_VIDEO_LIBRARY}" "${ARTICULATE_OPENCV_CORE_LIBRARY}")
  target_compile_definitions(ArticulateRegistrationBenchmark PRIVATE ARTICULATE_HAVE_OPENCV=1)
else ()
  target_compile_definitions(ArticulateRegistrationBenchmark PRIVATE ARTICULATE_HAVE_OPENCV=0)
endif ()

add_executable(ArticulateModelBenchmark BenchmarkModel.cxx)
target_link_libraries(ArticulateModelBenchmark PRIVATE Articulate::Model Eigen3::Eigen)

add_executable(ArticulateAnalysisBenchmark BenchmarkAnalysis.cxx)
target_link_libraries(ArticulateAnalysisBenchmark PRIVATE
  Articulate::Analysis Articulate::Synthesis Articulate::Model Articulate::Simulation Articulate::Speech Articulate::Views
  Articulate::Core VTK::CommonDataModel)

# Identity: transfer of the articulation to other people and head completion
# against the simulator's truth (thesis chapter 9).
add_executable(ArticulateIdentityBenchmark BenchmarkIdentity.cxx)
target_include_directories(ArticulateIdentityBenchmark PRIVATE "${CMAKE_SOURCE_DIR}/Modules/Model/Testing/Cxx")
target_link_libraries(ArticulateIdentityBenchmark PRIVATE
  Articulate::Model Articulate::Simulation Articulate::Speech Articulate::Core VTK::CommonDataModel)
