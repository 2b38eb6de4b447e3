/**
 * @class   vtkIdentityModel
 * @brief   A morphable model of identities: PCA of many people's neutral heads in correspondence (thesis chapter 9).
 *
 * Every input connection of port 0 is one person's neutral head, all with
 * the same vertices in the same order (in correspondence: vertex i is the
 * same point of every face, as in the simulator's identities or meshes a
 * user registered to one template). The output is the morphable model
 * polydata of MorphableModel.h (plain PCA: `Region` all 1), which
 * vtkMorphableModelWriter stores like the viseme model, with field data
 * `LandmarkMap` (the landmark map of the heads' vertex ids: the first head's
 * own `LandmarkMap` field data, as vtkParametricHeadSource gives, or
 * LandmarksFileName) that fitting a face to it needs (IdentityFit.h). The
 * model is in mm: heads whose map says other units (`units_to_mm`) are scaled. Only
 * the faces' surface keeps its polygons: with the simulator's integer
 * `Region` codes, the inside of the mouth (teeth, tongue, cavity) is left
 * out of the topology, not of the points.
 */
#ifndef vtkIdentityModel_h
#define vtkIdentityModel_h

#include "ArticulateModelModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // For std::string

class ARTICULATEMODEL_EXPORT vtkIdentityModel : public vtkPolyDataAlgorithm
{
public:
  static vtkIdentityModel* New();
  vtkTypeMacro(vtkIdentityModel, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Components kept (default 0: all, one fewer than the heads).
  vtkSetClampMacro(NumberOfComponents, int, 0, 10000);
  vtkGetMacro(NumberOfComponents, int);
  ///@}

  ///@{
  /// The heads' landmark map (JSON); empty (default): the first head's
  /// `LandmarkMap` field data.
  vtkSetStdStringFromCharMacro(LandmarksFileName);
  vtkGetCharFromStdStringMacro(LandmarksFileName);
  ///@}

  /// The last error as one line (also reported through vtkErrorMacro).
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkIdentityModel();
  ~vtkIdentityModel() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfComponents = 0;
  std::string LandmarksFileName;
  std::string ErrorMessage;

private:
  vtkIdentityModel(const vtkIdentityModel&) = delete;
  void operator=(const vtkIdentityModel&) = delete;
};

#endif
