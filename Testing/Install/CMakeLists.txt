# A consumer of the installed toolkit (Testing/Install/run.sh builds it against
# a temporary prefix): find_package with components, a pipeline of our filters.
cmake_minimum_required(VERSION 3.16)
project(ArticulateConsumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(Articulate 0.1 REQUIRED COMPONENTS Simulation Model)
add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE Articulate::Simulation Articulate::Model)
