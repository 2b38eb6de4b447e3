/**
 * @class   vtkForcedAligner
 * @brief   Aligns an audio file to its transcript: phone and word segments.
 *
 * Output port 0: phones (Start, End, Phoneme, Confidence), tiling the audio,
 * SIL in pauses; port 1: words. Thesis section 8.4.2, with Debian's
 * pocketsphinx and en-us model; pronunciations from the CMU dictionary, with
 * espeak-ng for missing words (see PocketsphinxAligner.h for the method,
 * the boundary refinement and the confidence). A failed alignment (no path,
 * silent audio, unknown words) fails the request with ErrorMessage.
 */
#ifndef vtkForcedAligner_h
#define vtkForcedAligner_h

#include "ArticulateSpeechModule.h" // For export macro
#include "vtkTableAlgorithm.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class ARTICULATESPEECH_EXPORT vtkForcedAligner : public vtkTableAlgorithm
{
public:
  static vtkForcedAligner* New();
  vtkTypeMacro(vtkForcedAligner, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The audio file (WAV, FLAC, OGG; any sample rate).
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// What is said.
  vtkSetStdStringFromCharMacro(Text);
  vtkGetCharFromStdStringMacro(Text);
  ///@}

  ///@{
  /// Pronunciation dictionary (CMU format); empty: Debian's CMU dictionary.
  vtkSetStdStringFromCharMacro(DictionaryFileName);
  vtkGetCharFromStdStringMacro(DictionaryFileName);
  ///@}

  ///@{
  /// Acoustic model folder; empty: Debian's en-us model. A speaker's adapted
  /// model (vtkSpeakerAdaptation, `articulate adapt`) goes here.
  vtkSetStdStringFromCharMacro(AcousticModel);
  vtkGetCharFromStdStringMacro(AcousticModel);
  ///@}

  ///@{
  /// Averaged alignment passes with shifted padding, 1-16 (default 1, as the kernel:
  /// at 200 frames/s more passes measured no gain, see BENCHMARKS.md).
  vtkSetClampMacro(Passes, int, 1, 16);
  vtkGetMacro(Passes, int);
  ///@}

  ///@{
  /// Allow pauses between words (default on).
  vtkSetMacro(OptionalSilence, bool);
  vtkGetMacro(OptionalSilence, bool);
  vtkBooleanMacro(OptionalSilence, bool);
  ///@}

  ///@{
  /// Recognizer frames per second, 50-400 (default 200, the kernel's: at
  /// 100 no phone can be shorter than 30 ms).
  vtkSetClampMacro(FrameRate, int, 50, 400);
  vtkGetMacro(FrameRate, int);
  ///@}

  ///@{
  /// Score the match for MatchFactor and the phones' Confidence (default
  /// on), from the forced path's own acoustic scores (see
  /// PocketsphinxAligner.h; next to nothing on top of the alignment).
  vtkSetMacro(MatchScoring, bool);
  vtkGetMacro(MatchScoring, bool);
  vtkBooleanMacro(MatchScoring, bool);
  ///@}

  ///@{
  /// Without a transcript: recognize the phones with the free phone loop
  /// instead of aligning Text (default off; the words' output stays empty).
  vtkSetMacro(RecognizePhones, bool);
  vtkGetMacro(RecognizePhones, bool);
  vtkBooleanMacro(RecognizePhones, bool);
  ///@}

  /// The audio's duration in seconds (after an update).
  vtkGetMacro(AudioDuration, double);

  /// How well the transcript fits the audio, (0, 1] (see PocketsphinxAligner.h).
  vtkGetMacro(MatchFactor, double);

  /// Notes of the last alignment (the audio's own, guessed words, poor match), one per line.
  vtkGetCharFromStdStringMacro(Warnings);
  vtkGetCharFromStdStringMacro(ErrorMessage);

  vtkTable* GetPhones() { return this->GetOutput(0); }
  vtkTable* GetWords() { return this->GetOutput(1); }

protected:
  vtkForcedAligner();
  ~vtkForcedAligner() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  std::string Text;
  std::string DictionaryFileName;
  std::string AcousticModel;
  int Passes = 1;
  bool OptionalSilence = true;
  int FrameRate = 200;
  bool MatchScoring = true;
  bool RecognizePhones = false;
  double MatchFactor = 0.0;
  double AudioDuration = 0.0;
  std::string Warnings;
  std::string ErrorMessage;

private:
  vtkForcedAligner(const vtkForcedAligner&) = delete;
  void operator=(const vtkForcedAligner&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
