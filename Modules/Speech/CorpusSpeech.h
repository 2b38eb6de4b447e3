/**
 * @file CorpusSpeech.h
 * @brief What a corpus sequence says: its transcript and the speech between its beeps.
 *
 * Shared by the stages that read a corpus's speech (vtkCorpusLabeling aligns
 * it, vtkSpeakerAdaptation adapts the acoustic model to it), so that both see
 * the same audio and the same text. Not wrapped: plain C++ helpers.
 */
#ifndef CorpusSpeech_h
#define CorpusSpeech_h

#include "ArticulateSpeechModule.h" // For export macro
#include "BeepSynchronization.h"    // For SessionSync
#include "SpeechAudio.h"            // For AudioSignal

#include <string> // For std::string

namespace articulate
{
/// The sequence's transcript: `transcript.txt` in its folder, else the
/// manifest's text; empty when neither says anything.
ARTICULATESPEECH_EXPORT std::string SequenceTranscript(const std::string& folder, const std::string& manifestText);

/// The audio from the end of the start beep to the onset of the end beep
/// (what is aligned); `offset` is where it starts in `audio`, seconds.
ARTICULATESPEECH_EXPORT AudioSignal SpeechBetweenBeeps(const AudioSignal& audio, const SessionSync& sync, double& offset);
} // namespace articulate

#endif
