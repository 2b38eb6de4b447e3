/**
 * @file SessionSyncFile.h
 * @brief `sync.json` of a labelled sequence: where its scan frames are in its audio, and back.
 *
 * Written by `articulate label` for each sequence; read by every stage that
 * puts a sequence's frames beside its sound (Export's video of a recorded
 * sequence, the cues in scan time). Keys: `start_beep`, `end_beep` (audio
 * seconds), `frames`, `frame_rate`, `mismatch_seconds`, `mismatch_frames`,
 * `speech` ([start, end] or null), `kept_frames` ([first, last]), `match`
 * (or null), `warnings`. Plain C++ kernel of Speech.
 */
#ifndef SessionSyncFile_h
#define SessionSyncFile_h

#include "ArticulateSpeechModule.h" // For export macro

#include <string> // For std::string
#include <vector> // For std::vector

namespace articulate
{
struct ARTICULATESPEECH_EXPORT SessionSyncRecord
{
  double StartBeep = 0.0; ///< audio time of the start beep's onset: scan frame 0 starts there
  double EndBeep = 0.0;
  int Frames = 0;
  double FrameRate = 40.0;
  double MismatchSeconds = 0.0;
  double MismatchFrames = 0.0;
  bool Heard = false; ///< speech found (SpeechStart, SpeechEnd valid)
  double SpeechStart = 0.0;
  double SpeechEnd = 0.0;
  int FirstKept = 0;
  int LastKept = 0;
  double Match = -1.0; ///< < 0: not measured
  std::vector<std::string> Warnings;

  /**
   * The audio time a frame time of the sequence stands for (frame i has time
   * i / FrameRate in the coefficient table and stands for the middle of its
   * capture, thesis 8.4.2): StartBeep + t + 0.5 / FrameRate.
   */
  double AudioTime(double frameTime) const { return this->StartBeep + frameTime + 0.5 / this->FrameRate; }
};

/// Writes the file atomically; std::runtime_error "FILE: reason".
ARTICULATESPEECH_EXPORT void WriteSessionSync(const std::string& fileName, const SessionSyncRecord& record);

/// Reads the file; std::runtime_error naming the file and the key that is wrong.
ARTICULATESPEECH_EXPORT SessionSyncRecord ReadSessionSync(const std::string& fileName);
} // namespace articulate

#endif
