add_subdirectory(Cxx)
