/**
 * @class   vtkHeadCompletion
 * @brief   Completes the viseme model's partial face into a whole head from an identity model (thesis 9.1, Fig 9.1).
 *
 * Port 0: the viseme model (MorphableModel.h). Port 1: an identity model
 * (vtkIdentityModel). The viseme model's neutral face (NeutralCoefficients;
 * the mean when none) is fitted into the identity model by its landmarks
 * (ModelLandmarksFileName or the model's `LandmarkMap` field data), and the
 * face is pasted onto the fitted head (HeadCompletion.h): each vertex of the
 * identity model's head takes the face where the face is, blended into the
 * fitted head over BorderWidth mm from the face's border, and the fitted
 * head elsewhere. The output is a model of the same format, components and
 * variances on the identity model's topology (a whole head), in the viseme
 * model's frame: every coefficient trajectory of the viseme model plays on
 * it, and it exports like any other model (glTF, meshes). Point data
 * `FaceShare` says how much of each vertex is the scanned face (1) or the
 * completion (0). The components fade to zero across the border, so the
 * head stays one head in every frame. The expression vectors of the viseme
 * model are not carried over.
 */
#ifndef vtkHeadCompletion_h
#define vtkHeadCompletion_h

#include "ArticulateModelModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // For std::string
#include <vector> // For std::vector

class ARTICULATEMODEL_EXPORT vtkHeadCompletion : public vtkPolyDataAlgorithm
{
public:
  static vtkHeadCompletion* New();
  vtkTypeMacro(vtkHeadCompletion, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The viseme model's landmark map (JSON); empty: its `LandmarkMap` field data.
  vtkSetStdStringFromCharMacro(ModelLandmarksFileName);
  vtkGetCharFromStdStringMacro(ModelLandmarksFileName);
  ///@}

  /// The viseme model's coefficients of its neutral face (default: none, the mean).
  void SetNeutralCoefficients(const std::vector<double>& coefficients);

  ///@{
  /// Width of the blend from the face's border inwards (mm, default 10).
  vtkSetClampMacro(BorderWidth, double, 0.1, 1000.0);
  vtkGetMacro(BorderWidth, double);
  ///@}
  ///@{
  /// A head vertex is on the face when the face passes this close (mm, default 4).
  vtkSetClampMacro(ProjectionTolerance, double, 0.01, 1000.0);
  vtkGetMacro(ProjectionTolerance, double);
  ///@}
  ///@{
  /// The head goes to the identity model's mean over this distance from the
  /// face (mm; default 0, off: the fitted head throughout).
  vtkSetClampMacro(BackBlendDistance, double, 0.0, 10000.0);
  vtkGetMacro(BackBlendDistance, double);
  ///@}

  ///@{
  /// After an update: the fit's RMS (mm) and the share of the head's
  /// vertices that come from the face (FaceShare = 1).
  vtkGetMacro(FitRMS, double);
  vtkGetMacro(FaceFraction, double);
  ///@}
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkHeadCompletion();
  ~vtkHeadCompletion() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string ModelLandmarksFileName;
  std::vector<double> NeutralCoefficients;
  double BorderWidth = 10.0;
  double ProjectionTolerance = 4.0;
  double BackBlendDistance = 0.0;
  double FitRMS = 0.0;
  double FaceFraction = 0.0;
  std::string ErrorMessage;

private:
  vtkHeadCompletion(const vtkHeadCompletion&) = delete;
  void operator=(const vtkHeadCompletion&) = delete;
};

#endif
