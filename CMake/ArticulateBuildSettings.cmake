# What every build of Articulate's modules shares: the toolkit's (top-level
# CMakeLists.txt) and the ParaView plugin's (Plugins/ParaView).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
# The VTK module system makes static libraries unless told otherwise, and
# Python (and client-server) wrapping of static modules fails.
set(BUILD_SHARED_LIBS ON)
