vtk_module_add_module(Articulate::Synthesis
  SOURCES
    TriphoneDatabase.cxx
    TriphoneSynthesis.cxx
  NOWRAP_HEADERS
    TriphoneDatabase.h
    TriphoneSynthesis.h)
vtk_module_link(Articulate::Synthesis PUBLIC Eigen3::Eigen)
