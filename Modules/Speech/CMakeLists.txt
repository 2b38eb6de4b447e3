find_package(PkgConfig REQUIRED)
pkg_check_modules(ARTICULATE_SPEECH_DEPS REQUIRED
  pocketsphinx sphinxbase sndfile samplerate espeak-ng)
# Debian's sphinxbase.pc names /usr/include/sphinxbase, which does not exist
# (the headers are under the multiarch folder): keep the folders that do.
set(articulate_speech_includes)
foreach (dir IN LISTS ARTICULATE_SPEECH_DEPS_INCLUDE_DIRS)
  if (EXISTS "${dir}")
    list(APPEND articulate_speech_includes "${dir}")
  endif ()
endforeach ()

# Data/pronunciation_reductions.tsv compiled into the library (no file at run time).
vtk_encode_string(
  INPUT         "${CMAKE_CURRENT_SOURCE_DIR}/../../Data/pronunciation_reductions.tsv"
  NAME          "ArticulateDataPronunciationReductions"
  BINARY NUL_TERMINATE
  SOURCE_OUTPUT articulate_speech_reductions_source)

set(classes
  vtkBeepSynchronizer
  vtkCorpusLabeling
  vtkForcedAligner
  vtkFrameLabeler
  vtkPronunciationDictionary
  vtkSpeakerAdaptation
  vtkSpeechSynthesizer)

vtk_module_add_module(Articulate::Speech
  CLASSES ${classes}
  SOURCES
    AlignmentEvaluation.cxx
    BeepSynchronization.cxx
    BoundaryRefinement.cxx
    CorpusSpeech.cxx
    EspeakSpeech.cxx
    PocketsphinxAligner.cxx
    SessionSyncFile.cxx
    SpeakerAdaptation.cxx
    SpeechAudio.cxx
    ${articulate_speech_reductions_source}
  NOWRAP_HEADERS
    AlignmentEvaluation.h
    BeepSynchronization.h
    BoundaryRefinement.h
    CorpusSpeech.h
    EspeakSpeech.h
    PocketsphinxAligner.h
    SessionSyncFile.h
    SpeakerAdaptation.h
    SpeechAudio.h)
vtk_module_include(Articulate::Speech PRIVATE ${articulate_speech_includes})
vtk_module_link(Articulate::Speech PRIVATE ${ARTICULATE_SPEECH_DEPS_LINK_LIBRARIES})
