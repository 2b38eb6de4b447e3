/**
 * @class   vtkMultistageFlow
 * @brief   The multistage optical flow over a sequence of maps, one time step at a time (thesis 8.3, Algorithm 4).
 *
 * Input 0 is a sequence of maps (time steps of 2D images with `Radius`,
 * `Texture`, `Valid`: vtkCylindricalProjection over an aligned scan
 * sequence); input 1, optional, the global reference map f_ref. For the
 * requested time step the output is frame i's flow field (`Flow`, cells):
 * from the local reference f_k (LocalReferenceFrame) to f_i, or, with a
 * reference connected, from f_ref's cells through G_k (the pre-alignment by
 * phase correlation, or PreAlignment when set, and the flow from f_ref to
 * f_k) to f_i. The induction of MultistageFlowEstimation.h runs from k
 * towards i and keeps its last state, so that time steps asked for in order
 * (k, k+1, ... or k, k-1, ...) cost one step each; it fetches the frames it
 * needs itself (CONTINUE_EXECUTING), one at a time. A frame without a
 * valid cell (one that could not be aligned) is gone over: its flow is the
 * frame's before, and the next frame steps from that one. A frame whose eyes
 * look closed (RegistrationQuality.h: the local reference's eyes lose their
 * contrast through its flow) gets its flow, but the next frame steps from
 * the last frame before it (HoldAcrossClosedEyes, default on): the lid
 * breaks the mapping there (thesis Fig. 8.5), and carried on it stayed
 * broken (the demo's corpus: every frame after a blink misregistered at the
 * eyes). Mode: multistage (default), absolute only or relative only (the
 * thesis's baselines).
 */
#ifndef vtkMultistageFlow_h
#define vtkMultistageFlow_h

#include "ArticulateRegistrationModule.h" // For export macro
#include "RegistrationQuality.h"          // For the eyes' default thresholds
#include "vtkImageAlgorithm.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class ARTICULATEREGISTRATION_EXPORT vtkMultistageFlow : public vtkImageAlgorithm
{
public:
  static vtkMultistageFlow* New();
  vtkTypeMacro(vtkMultistageFlow, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The global reference map (port 1, optional).
  void SetReferenceConnection(vtkAlgorithmOutput* reference) { this->SetInputConnection(1, reference); }

  ///@{
  /// The local reference f_k: a frame index of the sequence (default 0).
  vtkSetClampMacro(LocalReferenceFrame, int, 0, VTK_INT_MAX);
  vtkGetMacro(LocalReferenceFrame, int);
  ///@}

  enum Modes
  {
    MULTISTAGE = 0,
    ABSOLUTE_ONLY = 1,
    RELATIVE_ONLY = 2,
    THESIS_LITERAL = 3 ///< f_i^(1) resampled and blurred, a whole second flow, composed
  };
  ///@{
  vtkSetClampMacro(Mode, int, MULTISTAGE, THESIS_LITERAL);
  vtkGetMacro(Mode, int);
  ///@}

  ///@{
  /// Pyramid levels of each flow (0, the default: automatic, see vtkOpticalFlow).
  vtkSetClampMacro(PyramidLevels, int, 0, 8);
  vtkGetMacro(PyramidLevels, int);
  ///@}

  ///@{
  /// A given constant pre-alignment F_preK (cells) instead of phase
  /// correlation; UsePreAlignment off (default): phase correlation.
  vtkSetVector2Macro(PreAlignment, double);
  vtkGetVector2Macro(PreAlignment, double);
  vtkSetMacro(UsePreAlignment, bool);
  vtkGetMacro(UsePreAlignment, bool);
  vtkBooleanMacro(UsePreAlignment, bool);
  ///@}

  ///@{
  /// Whether the induction steps over frames whose eyes look closed (default on).
  vtkSetMacro(HoldAcrossClosedEyes, bool);
  vtkGetMacro(HoldAcrossClosedEyes, bool);
  vtkBooleanMacro(HoldAcrossClosedEyes, bool);
  /// What closed eyes are: vtkRegistrationQuality's thresholds, the same defaults.
  vtkSetClampMacro(ClosedEyeShare, double, 0.0, 1.0);
  vtkGetMacro(ClosedEyeShare, double);
  vtkSetClampMacro(ClosedEyeContrastLoss, double, 0.0, 1.0);
  vtkGetMacro(ClosedEyeContrastLoss, double);
  ///@}

  /// Steps of the induction computed since the last change (for the curious).
  vtkGetMacro(NumberOfSteps, int);
  /// The reason of the last failure, empty after a success.
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkMultistageFlow();
  ~vtkMultistageFlow() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int LocalReferenceFrame = 0;
  int Mode = MULTISTAGE;
  int PyramidLevels = 0;
  double PreAlignment[2] = { 0.0, 0.0 };
  bool UsePreAlignment = false;
  bool HoldAcrossClosedEyes = true;
  double ClosedEyeShare = articulate::RegistrationQualityOptions().ClosedEyeShare;
  double ClosedEyeContrastLoss = articulate::RegistrationQualityOptions().ClosedEyeContrastLoss;
  int NumberOfSteps = 0;
  std::string ErrorMessage;

private:
  vtkMultistageFlow(const vtkMultistageFlow&) = delete;
  void operator=(const vtkMultistageFlow&) = delete;
  struct State;
  std::unique_ptr<State> Internal;
};

#endif
