# Data/*.tsv compiled into the library, so the inventory needs no file at run time.
set(articulate_core_data_sources)
foreach (data IN ITEMS phonemes:Phonemes phoneme_aliases:PhonemeAliases viseme_groupings:VisemeGroupings)
  string(REPLACE ":" ";" data "${data}")
  list(GET data 0 file)
  list(GET data 1 name)
  vtk_encode_string(
    INPUT         "${CMAKE_CURRENT_SOURCE_DIR}/../../Data/${file}.tsv"
    NAME          "ArticulateData${name}"
    BINARY NUL_TERMINATE
    SOURCE_OUTPUT source)
  list(APPEND articulate_core_data_sources "${source}")
endforeach ()

set(classes
  vtkCorpusManifest
  vtkCorpusStage
  vtkFrameLabelsReader
  vtkPhonemeInventory
  vtkPhonemeSegmentReader
  vtkPhonemeSegmentWriter
  vtkScannerCalibration)

vtk_module_add_module(Articulate::Core
  CLASSES ${classes}
  SOURCES
    ArticulateAtomicFile.cxx
    ArticulateCollectionFile.cxx
    ArticulateCorpusLock.cxx
    ArticulateEyeSchedule.cxx
    ArticulateFrameLabels.cxx
    ArticulateImageFiles.cxx
    ArticulateJSON.cxx
    ArticulateProvenance.cxx
    ArticulateSubdivision.cxx
    ArticulateTSV.cxx
    MeshNormals.cxx
    PhonemeSegmentFormats.cxx
    PhonemeSegmentTable.cxx
    ProcessPipe.cxx
    ${articulate_core_data_sources}
  NOWRAP_HEADERS
    ArticulateAlgorithmErrors.h
    ArticulateArrayNames.h
    ArticulateAtomicFile.h
    ArticulateCollectionFile.h
    ArticulateCorpusLayout.h
    ArticulateCorpusLock.h
    ArticulateEyeSchedule.h
    ArticulateFrameLabels.h
    ArticulateImageFiles.h
    ArticulateJSON.h
    ArticulateNameIndex.h
    ArticulateProvenance.h
    ArticulateSmoothstep.h
    ArticulateSubdivision.h
    ArticulateTSV.h
    ArticulateTimeSteps.h
    MeshNormals.h
    PhonemeSegmentFormats.h
    PhonemeSegmentTable.h
    ProcessPipe.h)
# Public: every stage reads and writes its JSON files through ArticulateJSON.h.
vtk_module_link(Articulate::Core PUBLIC nlohmann_json::nlohmann_json)
# Subdivision (ArticulateSubdivision.h): Eigen's sparse matrices in its
# interface; OpenSubdiv inside. Debian's OpenSubdiv CMake package is broken
# (osdCPU_static names a missing libosdCPU.a): the shared library directly.
find_library(ARTICULATE_OSDCPU_LIBRARY osdCPU REQUIRED)
vtk_module_link(Articulate::Core PUBLIC Eigen3::Eigen PRIVATE "${ARTICULATE_OSDCPU_LIBRARY}")
vtk_module_include(Articulate::Core PRIVATE "${CMAKE_CURRENT_BINARY_DIR}")
# PNG images (ArticulateImageFiles.h): libpng itself, whose errors VTK's
# vtkPNGReader turns into crashes.
find_package(PNG REQUIRED)
vtk_module_link(Articulate::Core PRIVATE PNG::PNG)
