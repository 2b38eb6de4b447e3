/**
 * @class   vtkParametricHeadSource
 * @brief   The virtual actor's built-in head, articulated.
 *
 * Output: a vtkPolyData in mm (x to the actor's left, y up, z towards the
 * scanner) with point data `Region` (articulate::FaceRegion codes: skin,
 * upper lip, lower lip, rigid, eye, teeth, tongue, mouth cavity),
 * `RestPosition` (the point at rest, so that the true correspondence between
 * any two frames is the vertex id), `Albedo` (skin, white markers, white
 * lipstick, the eyes as the lids leave them) and `Marker` (the make-up marker
 * a vertex is painted with, -1 for none). The eight articulatory parameters (CoarticulationModel.h)
 * move jaw, lips and tongue; all 0 except a slight lip spread is rest (SIL).
 * See ParametricHead.h for the geometry. FaceShape makes it another person
 * (FaceShape.h: a seed or a JSON file); field data `FaceShape` (the
 * parameters' JSON) and `LandmarkMap` (the landmark map's JSON, in this
 * mesh's vertex ids) say who it is and where the features are.
 */
#ifndef vtkParametricHeadSource_h
#define vtkParametricHeadSource_h

#include "ArticulateSimulationModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // For std::string

class ARTICULATESIMULATION_EXPORT vtkParametricHeadSource : public vtkPolyDataAlgorithm
{
public:
  static vtkParametricHeadSource* New();
  vtkTypeMacro(vtkParametricHeadSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * jaw_open, lip_open, lip_spread, lip_round, upper_lip_raise,
   * lower_lip_tuck, lip_press, tongue_tip, each in [0, 1] (default: rest).
   */
  vtkSetVectorMacro(Articulation, double, 8);
  vtkGetVectorMacro(Articulation, double, 8);
  ///@}

  ///@{
  /**
   * A user's face mesh (.obj, .ply, .vtp) and its landmark map (JSON, see
   * Data/landmarks/) instead of the built-in head (both empty, the default).
   */
  vtkSetStdStringFromCharMacro(FaceFileName);
  vtkGetCharFromStdStringMacro(FaceFileName);
  vtkSetStdStringFromCharMacro(LandmarksFileName);
  vtkGetCharFromStdStringMacro(LandmarksFileName);
  ///@}

  ///@{
  /**
   * Who the actor is: empty (default) for the built-in actor, a number for a
   * seeded identity (articulate::DrawFaceShape), or a JSON file of shape
   * parameters (articulate::FaceShape::ToJSON).
   */
  vtkSetStdStringFromCharMacro(FaceShape);
  vtkGetCharFromStdStringMacro(FaceShape);
  ///@}
  ///@{
  /// Eyelid closure, 0 (open, default) to 1 (shut).
  vtkSetClampMacro(EyelidClosure, double, 0.0, 1.0);
  vtkGetMacro(EyelidClosure, double);
  ///@}

  ///@{
  /// Grid spacing around the head (degrees, default 2.5) and up it (mm, default 2.5).
  vtkSetClampMacro(PhiStep, double, 0.25, 20.0);
  vtkGetMacro(PhiStep, double);
  vtkSetClampMacro(HeightStep, double, 0.25, 20.0);
  vtkGetMacro(HeightStep, double);
  ///@}

protected:
  vtkParametricHeadSource();
  ~vtkParametricHeadSource() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Articulation[8];
  double EyelidClosure = 0.0;
  std::string FaceFileName;
  std::string LandmarksFileName;
  std::string FaceShape;
  double PhiStep = 2.5;
  double HeightStep = 2.5;

private:
  vtkParametricHeadSource(const vtkParametricHeadSource&) = delete;
  void operator=(const vtkParametricHeadSource&) = delete;
};

#endif
