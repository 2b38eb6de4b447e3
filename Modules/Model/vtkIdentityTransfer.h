/**
 * @class   vtkIdentityTransfer
 * @brief   Makes another person speak: the viseme model moved onto a novel identity (thesis 9.2, Eqs 9.1-9.6).
 *
 * Port 0: the viseme model (the model polydata of MorphableModel.h, as
 * vtkMorphableModelReader gives). Port 1: an identity model
 * (vtkIdentityModel). Port 2 (optional): the novel person's face, either a
 * mesh in correspondence with the identity model (FaceInCorrespondence: its
 * own vertices, in the frame of the identity model's heads, are S_novel)
 * or any face mesh with a landmark map (FaceLandmarksFileName, or the mesh's
 * `LandmarkMap` field data), which is fitted into the identity model first.
 * Without port 2, S_novel is the identity model's head of IdentityCoefficients.
 *
 * The viseme model's neutral face V_viseme (the model's shape at
 * NeutralCoefficients; the mean when none are given) is fitted into the
 * identity model by its landmarks (ModelLandmarksFileName, or the model's
 * `LandmarkMap` field data), which gives S_viseme and the mapping of its
 * vertices (IdentityFit.h); the morph Delta V_morph carries V_viseme to
 * V_novel (Eq. 9.6, IdentityTransfer.h). Output port 0 is a model of the same
 * format and components that plays every coefficient trajectory of the
 * viseme model on the novel face: Method NAIVE moves the mean by
 * Delta V_morph and keeps the components (the thesis), LOCAL_FRAMES (default)
 * also carries every component through the local linear map between the two
 * neutral faces, so the articulation is in proportion to the new face.
 * Output port 1 is the novel neutral face V_novel.
 *
 * Bad input is an error naming it: a model or face without landmarks, an id
 * out of range (a model of another resolution), a face not in correspondence
 * though said to be, NaN coordinates, no polygons. A novel identity far
 * outside the identity model is reported by its Mahalanobis distance
 * (GetFaceMahalanobis; a warning above FarIdentityDistance).
 */
#ifndef vtkIdentityTransfer_h
#define vtkIdentityTransfer_h

#include "ArticulateModelModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // For std::string
#include <vector> // For std::vector

class ARTICULATEMODEL_EXPORT vtkIdentityTransfer : public vtkPolyDataAlgorithm
{
public:
  static vtkIdentityTransfer* New();
  vtkTypeMacro(vtkIdentityTransfer, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Methods
  {
    NAIVE = 0,       ///< Eq. 9.6: the recorded displacements added unchanged
    LOCAL_FRAMES = 1 ///< the displacements through the local linear maps
  };
  ///@{
  vtkSetClampMacro(Method, int, NAIVE, LOCAL_FRAMES);
  vtkGetMacro(Method, int);
  void SetMethodToNaive() { this->SetMethod(NAIVE); }
  void SetMethodToLocalFrames() { this->SetMethod(LOCAL_FRAMES); }
  ///@}

  enum Mappings
  {
    CLOSEST_POINTS = 0,   ///< each vertex where the fitted head's surface is nearest
    CYLINDRICAL_FLOW = 1  ///< the registration's flow between the two surfaces' radius maps
  };
  ///@{
  /// How the viseme face's vertices find their points on the fitted head
  /// (IdentityFit.h, CylindricalCorrespondence.h); default CLOSEST_POINTS.
  vtkSetClampMacro(Mapping, int, CLOSEST_POINTS, CYLINDRICAL_FLOW);
  vtkGetMacro(Mapping, int);
  void SetMappingToClosestPoints() { this->SetMapping(CLOSEST_POINTS); }
  void SetMappingToCylindricalFlow() { this->SetMapping(CYLINDRICAL_FLOW); }
  ///@}

  ///@{
  /// Radius of the neighbourhood of a local linear map (mm, default 20:
  /// the best of 6-35 mm on simulated identities, BENCHMARKS.md).
  vtkSetClampMacro(FrameRadius, double, 1.0, 1000.0);
  vtkGetMacro(FrameRadius, double);
  ///@}
  ///@{
  /// Low-pass (mm) of the relief's change before the local maps are taken
  /// (IdentityTransfer.h); default 20, the best of 10-35 mm on simulated
  /// people with their own detail (BENCHMARKS.md); 0 switches it off.
  vtkSetClampMacro(MorphSmoothing, double, 0.0, 1000.0);
  vtkGetMacro(MorphSmoothing, double);
  ///@}

  ///@{
  /// The viseme model's landmark map (JSON, its vertex ids); empty: its `LandmarkMap` field data.
  vtkSetStdStringFromCharMacro(ModelLandmarksFileName);
  vtkGetCharFromStdStringMacro(ModelLandmarksFileName);
  ///@}

  ///@{
  /// The novel face's landmark map (a face not in correspondence); empty: its `LandmarkMap` field data.
  vtkSetStdStringFromCharMacro(FaceLandmarksFileName);
  vtkGetCharFromStdStringMacro(FaceLandmarksFileName);
  ///@}

  ///@{
  /// Whether the face on port 2 has the identity model's vertices (default off).
  vtkSetMacro(FaceInCorrespondence, bool);
  vtkGetMacro(FaceInCorrespondence, bool);
  vtkBooleanMacro(FaceInCorrespondence, bool);
  ///@}

  /// The novel identity's coefficients in the identity model (without port 2).
  void SetIdentityCoefficients(const std::vector<double>& coefficients);
  /// The viseme model's coefficients of its neutral face (default: none, the mean).
  void SetNeutralCoefficients(const std::vector<double>& coefficients);

  ///@{
  /// The fit's noise (mm, default 0.5) and outlier distance (mm, default 8).
  vtkSetClampMacro(NoiseDeviation, double, 1e-3, 100.0);
  vtkGetMacro(NoiseDeviation, double);
  vtkSetClampMacro(OutlierDistance, double, 0.1, 1000.0);
  vtkGetMacro(OutlierDistance, double);
  ///@}

  ///@{
  /// A novel identity farther than this (Mahalanobis distance) from the
  /// identity model's people gets a warning (default 0: sqrt(l) + 3 for l
  /// components, beyond which a chi-distributed draw lies 1 in 1000 times).
  vtkSetClampMacro(FarIdentityDistance, double, 0.0, 1e6);
  vtkGetMacro(FarIdentityDistance, double);
  ///@}

  ///@{
  /// After an update: the viseme face's fit (RMS mm over its mapped vertices,
  /// and the share mapped), the novel face's fit RMS (0 when it was not
  /// fitted), its Mahalanobis distance, its coefficients.
  vtkGetMacro(VisemeFitRMS, double);
  vtkGetMacro(VisemeMappedFraction, double);
  vtkGetMacro(FaceFitRMS, double);
  vtkGetMacro(FaceMahalanobis, double);
  const std::vector<double>& GetFaceCoefficients() const { return this->FaceCoefficients; }
  bool GetFaceIsFar() const { return this->FaceIsFar; }
  ///@}

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkIdentityTransfer();
  ~vtkIdentityTransfer() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Method = LOCAL_FRAMES;
  int Mapping = CLOSEST_POINTS;
  double FrameRadius = 20.0;
  double MorphSmoothing = 20.0;
  std::string ModelLandmarksFileName;
  std::string FaceLandmarksFileName;
  bool FaceInCorrespondence = false;
  std::vector<double> IdentityCoefficients;
  std::vector<double> NeutralCoefficients;
  double NoiseDeviation = 0.5;
  double OutlierDistance = 8.0;
  double FarIdentityDistance = 0.0;
  double VisemeFitRMS = 0.0;
  double VisemeMappedFraction = 0.0;
  double FaceFitRMS = 0.0;
  double FaceMahalanobis = 0.0;
  bool FaceIsFar = false;
  std::vector<double> FaceCoefficients;
  std::string ErrorMessage;

private:
  vtkIdentityTransfer(const vtkIdentityTransfer&) = delete;
  void operator=(const vtkIdentityTransfer&) = delete;
};

#endif
