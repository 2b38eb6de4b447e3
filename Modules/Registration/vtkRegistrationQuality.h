/**
 * @class   vtkRegistrationQuality
 * @brief   Flags the registered frames not to be trusted and sums a sequence's registration up (thesis 8.2, Fig. 8.5).
 *
 * Input 0 is a registered mesh (vtkCorrespondenceResampler: `Valid`,
 * `Texture`, `ValidFraction`) for the requested time step; input 1 the
 * reference map, whose darkest upper cells are the eyes; input 2, optional,
 * the frame's map (vtkAlignedCylindricalMap), whose `RegistrationProblem`
 * (a frame that could not be aligned) and `AlignmentResidual` count too;
 * input 3, optional with input 2, the flow from the reference's cells to the
 * frame (vtkMultistageFlow): with it the eyes are judged where their
 * surround moved (SurroundFlow, RegistrationQuality.h), as the multistage
 * flow's hold judges them, rather than from the mesh's texture, where the
 * flow may have followed a lid part way over the iris. Where the frame's map
 * says its texture was taken after its geometry (field data `TextureDelay`,
 * in frames: the thesis's scanner takes it half a frame later), the coverage
 * flagged is the frame's time's, interpolated between its texture's and the
 * previous frame's (where the filter saw that frame first, as
 * vtkCorpusRegistration's writer does, frame after frame; else the
 * texture's). The output is the mesh with the field array `Flagged` (1: not
 * to be trusted, RegistrationQuality.h, the thresholds below). Every frame that
 * passes is remembered (by its time step; cleared by ResetSummary or a
 * change of the filter): its problem, valid fraction and residual, and
 * which vertices it had, so that after a sequence GetSummary() and the
 * wrapped getters say what registration.json records, and GetCommonVertices
 * is the sequence's share of the common mask (thesis 8.2).
 */
#ifndef vtkRegistrationQuality_h
#define vtkRegistrationQuality_h

#include "ArticulateRegistrationModule.h" // For export macro
#include "RegistrationQuality.h"          // For EyeVertex
#include "RegistrationSummary.h"          // For RegisteredSequenceSummary
#include "vtkPolyDataAlgorithm.h"

#include <map>    // For std::map
#include <string> // For std::string
#include <vector> // For std::vector

class ARTICULATEREGISTRATION_EXPORT vtkRegistrationQuality : public vtkPolyDataAlgorithm
{
public:
  static vtkRegistrationQuality* New();
  vtkTypeMacro(vtkRegistrationQuality, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetReferenceMapData(vtkDataObject* map) { this->SetInputData(1, map); }
  void SetReferenceMapConnection(vtkAlgorithmOutput* map) { this->SetInputConnection(1, map); }
  void SetFrameMapConnection(vtkAlgorithmOutput* map) { this->SetInputConnection(2, map); }
  void SetFlowConnection(vtkAlgorithmOutput* flow) { this->SetInputConnection(3, flow); }

  ///@{
  /// The thresholds (RegistrationQualityOptions): fewest vertices found (0.7),
  /// the eyes' share of the upper half (0.02), the share of its contrast an
  /// iris under a lid loses (0.5), the share of covered eye vertices (0.35).
  vtkSetClampMacro(MinimumValidFraction, double, 0.0, 1.0);
  vtkGetMacro(MinimumValidFraction, double);
  vtkSetClampMacro(EyeShare, double, 0.0, 1.0);
  vtkGetMacro(EyeShare, double);
  vtkSetClampMacro(ClosedEyeContrastLoss, double, 0.0, 1.0);
  vtkGetMacro(ClosedEyeContrastLoss, double);
  vtkSetClampMacro(ClosedEyeShare, double, 0.0, 1.0);
  vtkGetMacro(ClosedEyeShare, double);
  /// The groups of eye cells kept, those of the greatest contrast (2: a
  /// face's eyes; 0: every group).
  vtkSetClampMacro(NumberOfEyes, int, 0, 100);
  vtkGetMacro(NumberOfEyes, int);
  /// The radius (cells) of an eye cell's surround; 0: a twentieth of the
  /// map's width, at least 2.
  vtkSetClampMacro(EyeSurroundRadius, int, 0, 1000);
  vtkGetMacro(EyeSurroundRadius, int);
  /// With the flow (input 3): cells an eye cell may move against its
  /// surround (0.5).
  vtkSetClampMacro(EyeFlowTolerance, double, 0.0, 100.0);
  vtkGetMacro(EyeFlowTolerance, double);
  ///@}

  ///@{
  /// With the flow (input 3): the sequence's local reference f_k (time step
  /// index, 0). From the time f_k is seen, the eyes are the reference's eye
  /// vertices that f_k shows open (EyesSeenOpen): a sequence reached through
  /// G_k is judged by its own lids, not by where the flow between sessions
  /// put the reference's irises. vtkCorpusRegistration's writer sees f_k
  /// first; frames seen before it use all of the reference's eye vertices.
  vtkSetClampMacro(LocalReferenceFrame, int, 0, VTK_INT_MAX);
  vtkGetMacro(LocalReferenceFrame, int);
  /// The eye vertices the frames are judged by now (all the reference's
  /// until f_k is seen).
  int GetNumberOfEyeVertices() const
  {
    return static_cast<int>((this->SequenceEyes.empty() ? this->Eyes : this->SequenceEyes).size());
  }
  ///@}

  ///@{
  /// What the frames seen so far say.
  void ResetSummary();
  int GetNumberOfFrames() const { return static_cast<int>(this->Frames.size()); }
  int GetNumberOfFlaggedFrames() const;
  /// The i-th flagged frame's index and reason, in frame order.
  int GetFlaggedFrame(int i) const;
  std::string GetFlagReason(int i) const;
  double GetMeanValidFraction() const;
  /// mm, over the frames that were aligned.
  double GetMeanAlignmentResidual() const;
  /// Per registered vertex: 1 where every frame seen had it.
  std::vector<int> GetCommonVertices() const { return this->Common; }
  /// The summary for registration.json (Id and Frames as given).
  articulate::RegisteredSequenceSummary GetSummary(const std::string& id, int frames) const;
  ///@}

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkRegistrationQuality();
  ~vtkRegistrationQuality() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double MinimumValidFraction = articulate::RegistrationQualityOptions().MinimumValidFraction;
  double EyeShare = articulate::RegistrationQualityOptions().EyeShare;
  double ClosedEyeContrastLoss = articulate::RegistrationQualityOptions().ClosedEyeContrastLoss;
  double ClosedEyeShare = articulate::RegistrationQualityOptions().ClosedEyeShare;
  int NumberOfEyes = articulate::RegistrationQualityOptions().NumberOfEyes;
  double EyeFlowTolerance = articulate::RegistrationQualityOptions().EyeFlowTolerance;
  int EyeSurroundRadius = articulate::RegistrationQualityOptions().EyeSurroundRadius;
  int LocalReferenceFrame = 0;
  std::string ErrorMessage;

  struct FrameRecord
  {
    std::string Problem;
    double EyeCoverage = -1.0;     ///< at the frame's time, what is flagged
    double TextureCoverage = -1.0; ///< of the frame's texture, at the texture's time
    double ValidFraction = 0.0;
    double Residual = 0.0;
    bool Aligned = false;
  };
  std::map<int, FrameRecord> Frames;
  /// The reference's texture and validity, and its eye vertices, read and
  /// found again only when the reference or the thresholds change.
  articulate::FlowMap ReferenceCells;
  std::vector<articulate::EyeVertex> Eyes;
  vtkMTimeType EyesTime = 0;
  /// Eyes that the local reference f_k showed open, once it was seen
  /// (empty before, or where f_k showed none: the reference's eyes stand).
  std::vector<articulate::EyeVertex> SequenceEyes;
  std::vector<int> Common;
  vtkMTimeType SummaryTime = 0;

private:
  vtkRegistrationQuality(const vtkRegistrationQuality&) = delete;
  void operator=(const vtkRegistrationQuality&) = delete;
};

#endif
