add_subdirectory(Cxx)
add_subdirectory(Python)
