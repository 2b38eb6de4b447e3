/**
 * @class   vtkSpeakerAdaptation
 * @brief   Adapts the acoustic model to a corpus's speaker from the corpus itself: what `articulate adapt` runs.
 *
 * For C++ and Python users alike. A corpus is one speaker reading 100+
 * sentences; Debian's en-us model was trained on many others. Every sequence
 * that speaks gives its speech between the beeps and its transcript
 * (CorpusSpeech.h, as vtkCorpusLabeling reads them), and SpeakerAdaptation.h
 * aligns them, adapts the model (MLLR, then MAP, with sphinxtrain) and
 * aligns again, while the likelihood grows by MinimumGain per frame, at most
 * MaximumIterations times. The adapted model folder is written whole or not
 * at all (OutputDirectory, default `CORPUS/acoustic-model`), with
 * `adaptation.json` (the iterations); vtkForcedAligner::SetAcousticModel
 * and vtkCorpusLabeling::SetAcousticModel use it. Run() returns false with
 * ErrorMessage on failure (sphinxtrain missing, no sequence that speaks).
 */
#ifndef vtkSpeakerAdaptation_h
#define vtkSpeakerAdaptation_h

#include "ArticulateSpeechModule.h" // For export macro
#include "vtkCorpusStage.h"

#include <string> // For std::string
#include <vector> // For std::vector

class ARTICULATESPEECH_EXPORT vtkSpeakerAdaptation : public vtkCorpusStage
{
public:
  static vtkSpeakerAdaptation* New();
  vtkTypeMacro(vtkSpeakerAdaptation, vtkCorpusStage);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The adapted model's folder (default empty: `CORPUS/acoustic-model`);
  /// a folder the toolkit wrote is replaced, a user's only with Force.
  vtkSetStdStringFromCharMacro(OutputDirectory);
  vtkGetCharFromStdStringMacro(OutputDirectory);
  vtkSetMacro(Force, bool);
  vtkGetMacro(Force, bool);
  ///@}
  ///@{
  /// The model to adapt (default empty: Debian's en-us model).
  vtkSetStdStringFromCharMacro(BaseModel);
  vtkGetCharFromStdStringMacro(BaseModel);
  ///@}
  ///@{
  /// At most this many align-and-adapt iterations, 1-10 (default 2: on the
  /// thesis corpus read by one voice the first gained 2.6 points of
  /// boundaries within 20 ms, the second 0.3, the third 0.1; BENCHMARKS.md).
  vtkSetClampMacro(MaximumIterations, int, 1, 10);
  vtkGetMacro(MaximumIterations, int);
  /// An iteration gaining less log-likelihood per frame is the last (default 1.0).
  vtkSetClampMacro(MinimumGain, double, 0.0, 1000.0);
  vtkGetMacro(MinimumGain, double);
  /// The global MLLR transform before MAP, and MAP itself (default both on).
  vtkSetMacro(Mllr, bool);
  vtkGetMacro(Mllr, bool);
  vtkBooleanMacro(Mllr, bool);
  vtkSetMacro(Map, bool);
  vtkGetMacro(Map, bool);
  vtkBooleanMacro(Map, bool);
  ///@}

  bool Run();

  ///@{
  /// After Run: the adapted model's folder, the sequences and seconds of
  /// speech adapted to, and each iteration's log-likelihood per frame
  /// before and after it (natural log, as sphinxtrain's bw measures).
  const char* GetAdaptedModel() const { return this->AdaptedModel.c_str(); }
  vtkGetMacro(NumberOfUtterances, int);
  vtkGetMacro(Seconds, double);
  int GetNumberOfIterations() const { return static_cast<int>(this->Before.size()); }
  double GetLogLikelihoodBefore(int i) const { return this->Before.at(static_cast<std::size_t>(i)); }
  double GetLogLikelihoodAfter(int i) const { return this->After.at(static_cast<std::size_t>(i)); }
  ///@}

protected:
  vtkSpeakerAdaptation() = default;
  ~vtkSpeakerAdaptation() override = default;

  std::string OutputDirectory;
  bool Force = false;
  std::string BaseModel;
  int MaximumIterations = 2;
  double MinimumGain = 1.0;
  bool Mllr = true;
  bool Map = true;
  std::string AdaptedModel;
  int NumberOfUtterances = 0;
  double Seconds = 0.0;
  std::vector<double> Before;
  std::vector<double> After;

private:
  vtkSpeakerAdaptation(const vtkSpeakerAdaptation&) = delete;
  void operator=(const vtkSpeakerAdaptation&) = delete;
};

#endif
