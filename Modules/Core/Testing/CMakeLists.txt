add_subdirectory(Cxx)
if (ARTICULATE_WRAP_PYTHON)
  add_subdirectory(Python)
endif ()
