/**
 * @class   vtkOpticalFlow
 * @brief   Coarse-to-fine optical flow between two maps (thesis 4.1, 8.2, Eqs 8.3-8.4).
 *
 * Input 0 is the map A the flow starts from (in registration: the
 * reference), input 1 the map B it finds A's cells in: A(p) ~ B(p + F(p)).
 * Both are 2D vtkImageData of the same size, such as the cylindrical maps of
 * vtkCylindricalProjection; the channels are the point arrays named with
 * AddChannel (default `Radius` and `Texture`: I = (r, g) of Eq. 8.2; an
 * image without them: its scalars), each
 * with its weight relative to the channel's typical amplitude (its standard
 * deviation over A), so that the default 1 for both counts r and g alike as
 * thesis 8.2 recommends. `Valid` arrays, when
 * present, keep invalid cells out.
 *
 * The output has A's geometry and the 2-component float `Flow` (du, dv, in
 * cells along the map's rows and columns) with `Reliable` (1 where the
 * window's contrast fixed the vector, 0 where the relaxation of thesis 4.1
 * set it). The kernel is articulate::EstimateFlow (OpticalFlowEstimation.h),
 * threaded with vtkSMPTools.
 */
#ifndef vtkOpticalFlow_h
#define vtkOpticalFlow_h

#include "ArticulateRegistrationModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <string> // For std::string
#include <vector> // For std::vector

namespace articulate
{
struct FlowOptions;
}

class ARTICULATEREGISTRATION_EXPORT vtkOpticalFlow : public vtkImageAlgorithm
{
public:
  static vtkOpticalFlow* New();
  vtkTypeMacro(vtkOpticalFlow, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The two maps: A (port 0) and B (port 1).
  void SetSourceConnection(vtkAlgorithmOutput* a) { this->SetInputConnection(0, a); }
  void SetTargetConnection(vtkAlgorithmOutput* b) { this->SetInputConnection(1, b); }

  ///@{
  /// The channels (point arrays; every component of each) and their weights
  /// relative to the channel's amplitude. None added: `Radius` and `Texture`,
  /// weight 1 each.
  void AddChannel(const char* arrayName, double weight = 1.0);
  void RemoveAllChannels();
  int GetNumberOfChannels() const { return static_cast<int>(this->ChannelNames.size()); }
  ///@}

  ///@{
  /// Pyramid levels (1: the map alone; 0, the default: automatic, the
  /// coarsest level's shorter side 32 cells or more).
  vtkSetClampMacro(PyramidLevels, int, 0, 8);
  vtkGetMacro(PyramidLevels, int);
  ///@}

  enum PyramidTypes
  {
    GAUSSIAN = 0,
    LAPLACIAN = 1
  };
  ///@{
  /// Gaussian (default: one face, many expressions) or Laplacian (sharp
  /// features lead: across identities), thesis 8.2.
  vtkSetClampMacro(PyramidType, int, GAUSSIAN, LAPLACIAN);
  vtkGetMacro(PyramidType, int);
  void SetPyramidTypeToGaussian() { this->SetPyramidType(GAUSSIAN); }
  void SetPyramidTypeToLaplacian() { this->SetPyramidType(LAPLACIAN); }
  ///@}

  ///@{
  /// The least-squares neighbourhood, odd (default 5: thesis 8.2's 5 x 5).
  vtkSetMacro(WindowSize, int);
  vtkGetMacro(WindowSize, int);
  ///@}

  ///@{
  /// Warping iterations per level (default 5; the thesis's form 3), and on
  /// the finest level when coarser ones came before it (FinestIterations,
  /// default 3: the coarser levels found the motion; 0: Iterations).
  vtkSetClampMacro(Iterations, int, 1, 100);
  vtkGetMacro(Iterations, int);
  vtkSetClampMacro(FinestIterations, int, 0, 100);
  vtkGetMacro(FinestIterations, int);
  ///@}

  ///@{
  /// The window's smaller eigenvalue per cell, in weighted units, below which
  /// a vector is left to the relaxation (default 0.01).
  void SetMinimumContrast(double value);
  vtkGetMacro(MinimumContrast, double);
  ///@}

  ///@{
  /// Relaxation sweeps after each level (default 30; 0: none).
  vtkSetClampMacro(RelaxationSweeps, int, 0, 100000);
  vtkGetMacro(RelaxationSweeps, int);
  ///@}

  ///@{
  /// The combined local-global flow (FlowOptions::Smoothness, default
  /// 0.3): the weight of the flow's smoothness against the windows' data
  /// term, relative to the mean contrast, solved for all cells at once with SmoothingSweeps (10) sweeps per
  /// warping iteration; 0: the thesis's local solve and relaxation.
  void SetSmoothness(double value); // clamped to [0, 1e6]
  vtkGetMacro(Smoothness, double);
  vtkSetClampMacro(SmoothingSweeps, int, 1, 10000);
  vtkGetMacro(SmoothingSweeps, int);
  ///@}
  ///@{
  /// Cells a vector may move in one warping iteration (default 1).
  vtkSetClampMacro(MaximumStep, double, 0.01, 1e6);
  vtkGetMacro(MaximumStep, double);
  ///@}
  ///@{
  /// The neighbours' flows each cell may take on the coarser levels
  /// (FlowOptions::CandidateDistance): at CandidateDistance cells (default
  /// 2) and that doubled CandidateSteps - 1 times (default 2 steps; 0: none),
  /// where a candidate's photometric cost is under CandidateMargin (0.5)
  /// times the cell's own.
  vtkSetClampMacro(CandidateDistance, int, 1, 64);
  vtkGetMacro(CandidateDistance, int);
  vtkSetClampMacro(CandidateSteps, int, 0, 6);
  vtkGetMacro(CandidateSteps, int);
  void SetCandidateMargin(double value); // clamped to [0, 1]
  vtkGetMacro(CandidateMargin, double);
  ///@}
  ///@{
  /// The scales of the robust (Charbonnier) data and smoothness penalties
  /// and of the smoothness's edge-awareness (0, the default: quadratic, the
  /// same everywhere), gradient constancy's weight (0: none; for
  /// photographs, e.g. 1), and the size of a median filter over the flow
  /// after each warping iteration (0: none).
  vtkSetClampMacro(DataScale, double, 0.0, 1e6);
  vtkGetMacro(DataScale, double);
  vtkSetClampMacro(SmoothnessScale, double, 0.0, 1e6);
  vtkGetMacro(SmoothnessScale, double);
  vtkSetClampMacro(EdgeScale, double, 0.0, 1e6);
  vtkGetMacro(EdgeScale, double);
  void SetGradientConstancy(double value); // clamped to [0, 1e6]
  vtkGetMacro(GradientConstancy, double);
  vtkSetClampMacro(MedianSize, int, 0, 15);
  vtkGetMacro(MedianSize, int);
  ///@}
  enum Forms
  {
    AUTOMATIC = 0,
    AS_SET = 1
  };
  ///@{
  /// Which settings a pair is matched with. AUTOMATIC (the default): a map
  /// (Radius and Texture, the default channels) with the settings above, a
  /// photograph (an image's scalars) with the photographs' smoothness,
  /// gradient constancy, contrast threshold and candidate margin
  /// (PhotographFlowOptions) wherever those four were not set: the settings
  /// that suit the face maps were 4.65 px on the Motorcycle pair, the
  /// photographs' 2.39 against DIS MEDIUM's 2.64, and the photographs' cost
  /// the face maps (BENCHMARKS.md). AS_SET: the settings above for any
  /// input. The three presets below set AS_SET.
  vtkSetClampMacro(Form, int, AUTOMATIC, AS_SET);
  vtkGetMacro(Form, int);
  ///@}
  /// Every setting above to the defaults, the maps' (FlowOptions), for any input.
  void SetToMapForm();
  /// Every setting above to the thesis's form (ThesisFlowOptions): each
  /// window solved alone, 3 iterations, the unreliable cells relaxed, no
  /// candidates. The channels stay.
  void SetToThesisForm();
  /// Every setting above to the photographs' (PhotographFlowOptions): weaker
  /// smoothness, gradient constancy, a lower contrast threshold.
  void SetToPhotographForm();
  /// The reason of the last failure, empty after a success.
  vtkGetCharFromStdStringMacro(ErrorMessage);

  ///@{
  /// After an update: the mean length of the vectors (cells) and the share of them that are reliable.
  vtkGetMacro(MeanDisplacement, double);
  vtkGetMacro(ReliableFraction, double);
  ///@}

protected:
  vtkOpticalFlow();
  ~vtkOpticalFlow() override = default;

  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::vector<std::string> ChannelNames;
  std::vector<double> ChannelWeights;
  // The kernel's defaults (OpticalFlowEstimation.h's FlowOptions), set in
  // the constructor: written once.
  int PyramidLevels;
  int PyramidType;
  int WindowSize;
  int Iterations;
  int FinestIterations;
  double MinimumContrast;
  int RelaxationSweeps;
  double Smoothness;
  int SmoothingSweeps;
  double MaximumStep;
  int CandidateDistance;
  int CandidateSteps;
  double CandidateMargin;
  double DataScale;
  double SmoothnessScale;
  double EdgeScale;
  double GradientConstancy;
  int MedianSize;
  int Form = AUTOMATIC;
  /// Which of the four settings a photograph takes from PhotographFlowOptions
  /// were set: those keep their value.
  struct
  {
    bool Smoothness = false, GradientConstancy = false, MinimumContrast = false, CandidateMargin = false;
  } Set;
  std::string ErrorMessage;
  double MeanDisplacement = 0.0;
  double ReliableFraction = 0.0;

private:
  void ApplyOptions(const articulate::FlowOptions& options);
  articulate::FlowOptions CollectOptions() const;
  void ApplyPreset(const articulate::FlowOptions& options);
  vtkOpticalFlow(const vtkOpticalFlow&) = delete;
  void operator=(const vtkOpticalFlow&) = delete;
};

#endif
