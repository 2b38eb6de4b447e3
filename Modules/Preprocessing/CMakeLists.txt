set(classes
  vtkCorpusPreprocessing
  vtkCylindricalProjection
  vtkHoleFillFilter
  vtkMarkerTracker
  vtkMouthCavityFilter
  vtkRigidHeadAlignment
  vtkStripeSmoothingFilter)

vtk_module_add_module(Articulate::Preprocessing
  CLASSES ${classes}
  SOURCES
    AbsoluteOrientation.cxx
    BiharmonicFilling.cxx
    HoleFilling.cxx
    LipstickSearch.cxx
    MarkerTable.cxx
    MarkerTracking.cxx
    MouthInterior.cxx
    RegionLabelling.cxx
    RigidHeadAlignmentICP.cxx
    ScanFrameArrays.cxx
    StripeSmoothing.cxx
  NOWRAP_HEADERS
    AbsoluteOrientation.h
    BiharmonicFilling.h
    HoleFilling.h
    LipstickSearch.h
    MarkerTable.h
    MarkerTracking.h
    MouthInterior.h
    RegionLabelling.h
    RigidHeadAlignmentICP.h
    ScanFrameArrays.h
    StripeSmoothing.h)
vtk_module_link(Articulate::Preprocessing PRIVATE Eigen3::Eigen)
# The pixel loops vectorize only where both sides of a select may be computed.
set_source_files_properties(BiharmonicFilling.cxx HoleFilling.cxx LipstickSearch.cxx MouthInterior.cxx RegionLabelling.cxx StripeSmoothing.cxx PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
# PCL's ICP for the optional refinement of the rigid alignment. Its CMake
# package would find VTK again (see Acquisition's tests): the headers and
# the libraries are enough.
find_path(ARTICULATE_PCL_REGISTRATION_INCLUDE_DIR pcl/registration/icp.h PATH_SUFFIXES pcl-1.13 pcl-1.12)
find_library(ARTICULATE_PCL_REGISTRATION_LIBRARY pcl_registration)
find_library(ARTICULATE_PCL_SEARCH_LIBRARY pcl_search)
find_library(ARTICULATE_PCL_KDTREE_LIBRARY pcl_kdtree)
find_library(ARTICULATE_PCL_COMMON_LIBRARY_FOR_ICP pcl_common)
if (ARTICULATE_PCL_REGISTRATION_INCLUDE_DIR AND ARTICULATE_PCL_REGISTRATION_LIBRARY AND ARTICULATE_PCL_SEARCH_LIBRARY
    AND ARTICULATE_PCL_KDTREE_LIBRARY AND ARTICULATE_PCL_COMMON_LIBRARY_FOR_ICP)
  vtk_module_include(Articulate::Preprocessing PRIVATE "${ARTICULATE_PCL_REGISTRATION_INCLUDE_DIR}")
  vtk_module_link(Articulate::Preprocessing PRIVATE "${ARTICULATE_PCL_REGISTRATION_LIBRARY}" "${ARTICULATE_PCL_SEARCH_LIBRARY}"
    "${ARTICULATE_PCL_KDTREE_LIBRARY}" "${ARTICULATE_PCL_COMMON_LIBRARY_FOR_ICP}")
  vtk_module_definitions(Articulate::Preprocessing PRIVATE ARTICULATE_HAVE_PCL=1)
else ()
  message(STATUS "PCL's registration not found: vtkRigidHeadAlignment's ICP refinement reports that it is missing")
  vtk_module_definitions(Articulate::Preprocessing PRIVATE ARTICULATE_HAVE_PCL=0)
endif ()
