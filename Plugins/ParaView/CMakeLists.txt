# The ParaView plugin: our readers and main filters in ParaView 5.11, built
# against ParaView's own VTK (not Debian's VTK 9.1, which the toolkit uses),
# so as a project of its own in a build folder of its own:
#   Utilities/setup.sh builds it in BUILD/paraview-plugin (or: cmake -S Plugins/ParaView -B B -DParaView_DIR=...)
# Loaded by pvbatch/pvpython with LoadPlugin (Testing/ParaView/run_plugin.py).
cmake_minimum_required(VERSION 3.16)
# One version for the toolkit and its plugin: the top-level project's.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/../../CMakeLists.txt" articulate_project_line
  REGEX "^project\\(Articulate VERSION [0-9.]+")
string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" articulate_version "${articulate_project_line}")
project(ArticulateParaView VERSION "${articulate_version}" LANGUAGES C CXX)

include("${CMAKE_CURRENT_SOURCE_DIR}/../../CMake/ArticulateBuildSettings.cmake")

# The server side only: the pq* (Qt) components would want the Qt development packages.
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingCore RemotingServerManager)
find_package(nlohmann_json 3 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
# The plugin finds our module libraries beside it, in any prefix.
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)
set(CMAKE_INSTALL_RPATH "$ORIGIN;$ORIGIN/..")

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS  articulate_plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  PLUGINS           ${articulate_plugins}
  AUTOLOAD          ${articulate_plugins}
  PLUGINS_FILE_NAME "articulate.paraview.xml")
