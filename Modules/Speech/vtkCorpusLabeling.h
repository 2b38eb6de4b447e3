/**
 * @class   vtkCorpusLabeling
 * @brief   Labels every sequence of a corpus with its phonemes (thesis 8.4.2): what `articulate label` runs.
 *
 * For C++ and Python users alike. For each sequence that speaks (not an
 * expression sequence): the start and end beeps give each scan frame's time
 * in the audio (BeepSynchronization.h); the transcript (`transcript.txt`,
 * else the manifest's text) is aligned between the beeps with pocketsphinx
 * (written to `phonemes.tsv`), or SegmentsFile (a file name inside each
 * sequence's folder) gives the segments; the frames to keep run from Lead
 * seconds before the speech heard to Lag after it, widened to where the
 * motion stays (MotionFile, one value a frame, or MotionFromScans: the share
 * of 4 x 4 depth blocks that moved more than 1 mm since the frame before),
 * or KeepFirst..KeepLast; every frame gets its phoneme and viseme flag.
 * Written beside the sequence's audio: `labels.tsv` (frame, time, phoneme,
 * is_viseme, kept), `triphones.tsv`, `sync.json` (SessionSyncFile.h).
 * Run() returns false with ErrorMessage ("sequence ID: reason") at the first
 * sequence that cannot be labelled; the warnings of each sequence are kept.
 */
#ifndef vtkCorpusLabeling_h
#define vtkCorpusLabeling_h

#include "ArticulateSpeechModule.h" // For export macro
#include "vtkCorpusStage.h"

#include <string> // For std::string
#include <vector> // For std::vector

class ARTICULATESPEECH_EXPORT vtkCorpusLabeling : public vtkCorpusStage
{
public:
  static vtkCorpusLabeling* New();
  vtkTypeMacro(vtkCorpusLabeling, vtkCorpusStage);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Seconds kept before the speech starts and after it ends (default 0.15 each:
  /// the mouth opens before the sound is heard).
  vtkSetClampMacro(Lead, double, 0.0, 60.0);
  vtkGetMacro(Lead, double);
  vtkSetClampMacro(Lag, double, 0.0, 60.0);
  vtkGetMacro(Lag, double);
  ///@}

  ///@{
  /// Another aligner's segments instead of pocketsphinx: a file name in each sequence's folder (default empty).
  vtkSetStdStringFromCharMacro(SegmentsFile);
  vtkGetCharFromStdStringMacro(SegmentsFile);
  /// Per-frame motion: a file in each sequence's folder, or from its scans (default neither).
  vtkSetStdStringFromCharMacro(MotionFile);
  vtkGetCharFromStdStringMacro(MotionFile);
  vtkSetMacro(MotionFromScans, bool);
  vtkGetMacro(MotionFromScans, bool);
  /// The frames to keep, instead of the speech's span (default -1: from the speech).
  vtkSetMacro(KeepFirst, int);
  vtkGetMacro(KeepFirst, int);
  vtkSetMacro(KeepLast, int);
  vtkGetMacro(KeepLast, int);
  /// The acoustic model folder to align with (default empty: Debian's en-us
  /// model; `CORPUS/acoustic-model` after `articulate adapt`).
  vtkSetStdStringFromCharMacro(AcousticModel);
  vtkGetCharFromStdStringMacro(AcousticModel);
  /// Adapt the acoustic model to the corpus's speaker first (vtkSpeakerAdaptation,
  /// written to `CORPUS/acoustic-model`) and align with it (default off).
  vtkSetMacro(AdaptToSpeaker, bool);
  vtkGetMacro(AdaptToSpeaker, bool);
  vtkBooleanMacro(AdaptToSpeaker, bool);
  /// Alignment passes (default 1).
  vtkSetClampMacro(Passes, int, 1, 10);
  vtkGetMacro(Passes, int);
  ///@}

  bool Run();

  ///@{
  /// After Run: the sequences labelled, the ones that speak not (expressions), and the warnings ("ID: text").
  vtkGetMacro(NumberOfLabelled, int);
  vtkGetMacro(NumberOfSequences, int);
  ///@}

protected:
  vtkCorpusLabeling() = default;
  ~vtkCorpusLabeling() override = default;

  double Lead = 0.15;
  double Lag = 0.15;
  std::string SegmentsFile;
  std::string MotionFile;
  bool MotionFromScans = false;
  int KeepFirst = -1;
  int KeepLast = -1;
  int Passes = 1;
  std::string AcousticModel;
  bool AdaptToSpeaker = false;
  int NumberOfLabelled = 0;
  int NumberOfSequences = 0;

private:
  vtkCorpusLabeling(const vtkCorpusLabeling&) = delete;
  void operator=(const vtkCorpusLabeling&) = delete;
};

#endif
