/**
 * @class   vtkCorpusRegistration
 * @brief   Registers every sequence of a corpus to one reference frame (thesis 8.1-8.3): what `articulate register` runs.
 *
 * For C++ and Python users alike. The reference is a frame of a sequence
 * (ReferenceSequence, empty: the manifest's first; ReferenceFrame, default
 * 0: the still start, mouth closed). Its markers are tracked
 * (vtkMarkerTracker) and its map made around a fitted axis; every sequence's
 * markers are tracked and named after the reference's (MatchMarkerSets), and
 * each sequence runs one pipeline, streamed a frame at a time:
 *
 *   scans (preprocessed/<id>/scans.pvd, else sequences/<id>/scans.pvd)
 *     -> vtkAlignedCylindricalMap (markers, the reference's axis, the common mask when Crop)
 *     -> vtkMultistageFlow (f_k: the reference frame, or each sequence's frame 0 reached through G_k)
 *     -> vtkCorrespondenceResampler -> vtkRegistrationQuality -> vtkMeshSequenceWriter
 *
 * into `registered/<id>/` (frames.pvd, frames/, markers.tsv), each folder
 * replaced only when complete. With Crop, a first pass (vtkCommonMask over
 * every sequence) crops the maps to the cells all frames have (thesis 8.2).
 * Then `registered/common_mask.vti` (the vertices every frame of every
 * sequence has) and `registered/registration.json` (RegistrationSummary.h).
 * Sequences run NumberOfThreads at a time (vtkSMPTools) and over the
 * processes of Controller (MPI: sequence s on rank s mod ranks; rank 0
 * writes the corpus files). Run() returns false with ErrorMessage at the
 * first failure; progress events count the frames written.
 */
#ifndef vtkCorpusRegistration_h
#define vtkCorpusRegistration_h

#include "ArticulateRegistrationModule.h" // For export macro
#include "RegistrationQuality.h"          // For RegistrationQualityOptions
#include "RegistrationSummary.h"          // For RegistrationSummary
#include "vtkCorpusStage.h"
#include "vtkSmartPointer.h" // For vtkSmartPointer

#include <mutex>  // For std::mutex
#include <string> // For std::string
#include <vector> // For std::vector

class vtkMultiProcessController;

class ARTICULATEREGISTRATION_EXPORT vtkCorpusRegistration : public vtkCorpusStage
{
public:
  static vtkCorpusRegistration* New();
  vtkTypeMacro(vtkCorpusRegistration, vtkCorpusStage);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The reference frame: a sequence id (default empty: the first) and a frame (default 0).
  vtkSetStdStringFromCharMacro(ReferenceSequence);
  vtkGetCharFromStdStringMacro(ReferenceSequence);
  vtkSetClampMacro(ReferenceFrame, int, 0, VTK_INT_MAX);
  vtkGetMacro(ReferenceFrame, int);
  ///@}

  ///@{
  /// vtkMultistageFlow's mode (default MULTISTAGE), by number or by name
  /// (multistage, literal, absolute, relative; false for another name).
  vtkSetClampMacro(Mode, int, 0, 3);
  vtkGetMacro(Mode, int);
  bool SetModeByName(const std::string& name);
  std::string GetModeName() const;
  ///@}

  ///@{
  /// Map cells (default 256 x 256, at least 16 x 16) and the flows' pyramid levels (default 0: automatic).
  vtkSetVector2Macro(MapSize, int);
  vtkGetVector2Macro(MapSize, int);
  vtkSetClampMacro(PyramidLevels, int, 0, 8);
  vtkGetMacro(PyramidLevels, int);
  ///@}

  ///@{
  /// Crop the maps to the corpus's common mask first (default off), refine the alignment by ICP (default off).
  vtkSetMacro(Crop, bool);
  vtkGetMacro(Crop, bool);
  vtkBooleanMacro(Crop, bool);
  vtkSetMacro(RefineWithICP, bool);
  vtkGetMacro(RefineWithICP, bool);
  vtkBooleanMacro(RefineWithICP, bool);
  ///@}

  ///@{
  /// Sequences registered at once (default 1).
  vtkSetClampMacro(NumberOfThreads, int, 1, 256);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /// The quality flags (vtkRegistrationQuality's thresholds, same defaults).
  vtkSetClampMacro(MinimumValidFraction, double, 0.0, 1.0);
  vtkGetMacro(MinimumValidFraction, double);
  vtkSetClampMacro(ClosedEyeContrastLoss, double, 0.0, 1.0);
  vtkGetMacro(ClosedEyeContrastLoss, double);
  vtkSetClampMacro(ClosedEyeShare, double, 0.0, 1.0);
  vtkGetMacro(ClosedEyeShare, double);
  ///@}

  ///@{
  /// The processes to share the sequences with (default none: this process does all).
  void SetController(vtkMultiProcessController* controller);
  vtkMultiProcessController* GetController();
  ///@}

  bool Run();

  ///@{
  /// After Run (on rank 0: every sequence's): the summary that registration.json holds.
  const articulate::RegistrationSummary& GetSummary() const { return this->Summary; }
  int GetNumberOfSequences() const { return static_cast<int>(this->Summary.Sequences.size()); }
  /// Map cells kept by the crop (0 without Crop), and the processes the work ran on.
  vtkGetMacro(NumberOfCommonCells, long);
  vtkGetMacro(NumberOfProcesses, int);
  /// Its notes (vtkCorpusStage::GetNote): what each sequence's tracking found ("ID: N markers, M marker-frames lost").
  ///@}

protected:
  vtkCorpusRegistration();
  ~vtkCorpusRegistration() override;

  std::string ReferenceSequence;
  int ReferenceFrame = 0;
  int Mode = 0;
  int MapSize[2] = { 256, 256 };
  int PyramidLevels = 0;
  bool Crop = false;
  bool RefineWithICP = false;
  int NumberOfThreads = 1;
  double MinimumValidFraction = articulate::RegistrationQualityOptions().MinimumValidFraction;
  double ClosedEyeContrastLoss = articulate::RegistrationQualityOptions().ClosedEyeContrastLoss;
  double ClosedEyeShare = articulate::RegistrationQualityOptions().ClosedEyeShare;
  vtkSmartPointer<vtkMultiProcessController> Controller;
  articulate::RegistrationSummary Summary;
  long NumberOfCommonCells = 0;
  int NumberOfProcesses = 1;

private:
  vtkCorpusRegistration(const vtkCorpusRegistration&) = delete;
  void operator=(const vtkCorpusRegistration&) = delete;
  struct Reference;
  struct Sequence;
  void Note(const std::string& note);
  /// A sequence's markers tracked and named after the reference's (MatchMarkerSets).
  Sequence NameMarkers(const Reference& ref, const std::string& id, const std::string& scans);
  void PrepareReference(Reference& ref, const std::vector<std::string>& ids);
  void CropToCommonMask(Reference& ref, const std::vector<std::string>& ids, const std::vector<std::size_t>& mine);
  articulate::RegisteredSequenceSummary RegisterOne(const Reference& ref, const std::string& id, std::vector<int>& common);
  /// This rank's sequences (`mine`, indices into `ids`), NumberOfThreads at a
  /// time: each one's summary or failure, and the vertices all of them have.
  void RegisterSequences(const Reference& ref, const std::vector<std::string>& ids, const std::vector<std::size_t>& mine,
    std::vector<articulate::RegisteredSequenceSummary>& results, std::vector<std::string>& failures,
    std::vector<int>& common);
  void ReportFrames(int frames);
  std::mutex Lock;
  long FramesDone = 0;
  long FramesTotal = 0;
};

#endif
