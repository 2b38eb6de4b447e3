/**
 * @class   vtkEyelidMotion
 * @brief   Adds the eyelid motion of the corpus's recorded blinks (thesis 12.2, Fig. 12.2) to a morphable model.
 *
 * Input 0 is the model polydata (its points the mean face, its `Region` the
 * mouth region, whose texture changes with speech and is left out); every
 * connection of input 1 a registered speech sequence with all its frames
 * (vtkRegisteredMeshReader with SkipFlaggedFrames off: time step i is frame
 * i), added with AddSequence and the frames the registration flagged for
 * closed eyes (IsClosedEyesProblem of registration.json's reasons). Each
 * run of closed-eye frames is a recorded blink, its open face the mean of
 * the OpenNeighbours open frames either side; vertices the registration did
 * not find in a frame (`Valid` 0) are not used from it. EyelidMotion.h
 * learns the shut lid and its order, which the output (a copy of the model)
 * holds as `EyelidDisplacement`, `EyelidTextureChange`, `EyelidOrder` and
 * field data `EyelidBlinks`; vtkMorphableModelWriter stores them and
 * vtkModelReconstruction blinks and moves the eyes with them. Without a
 * closed-eye frame, or where no vertex changes enough, the output is the
 * model unchanged and GetNumberOfBlinks() is 0.
 */
#ifndef vtkEyelidMotion_h
#define vtkEyelidMotion_h

#include "ArticulateModelModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // For std::string
#include <vector> // For std::vector

class vtkIntArray;

class ARTICULATEMODEL_EXPORT vtkEyelidMotion : public vtkPolyDataAlgorithm
{
public:
  static vtkEyelidMotion* New();
  vtkTypeMacro(vtkEyelidMotion, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetModelConnection(vtkAlgorithmOutput* model) { this->SetInputConnection(0, model); }
  /// A registered sequence (every frame a time step) and its closed-eye frames (may be null: none).
  void AddSequence(vtkAlgorithmOutput* sequence, vtkIntArray* closedEyeFrames);
  void RemoveAllSequences();

  ///@{
  /// EyelidMotionOptions: the least texture change of the opening (20 grey
  /// levels), the open frames around a blink (3), whether the lid's edge is
  /// a straight line across each eye (on).
  vtkSetClampMacro(MinimumTextureChange, double, 0.0, 255.0);
  vtkGetMacro(MinimumTextureChange, double);
  vtkSetClampMacro(OpenNeighbours, int, 1, 100);
  vtkGetMacro(OpenNeighbours, int);
  vtkSetMacro(StraightLid, bool);
  vtkGetMacro(StraightLid, bool);
  vtkBooleanMacro(StraightLid, bool);
  ///@}

  ///@{
  /// Keep only the lid's displacement along the mean face's normals (default
  /// on): over a blink the registration holds the grid, and what a vertex
  /// moves along the surface then is mostly the mapping's drift. On the
  /// virtual actor, whose lid moves along z, it costs accuracy (the
  /// half-closed lid 0.67 mm RMS from the actor's against 0.30 without:
  /// TestEyelidMotion); on registered corpora it removes drift of several mm.
  vtkSetMacro(AlongNormals, bool);
  vtkGetMacro(AlongNormals, bool);
  vtkBooleanMacro(AlongNormals, bool);
  ///@}

  /// After an update: the blinks learned from, and the vertices of the eyes' opening.
  vtkGetMacro(NumberOfBlinks, int);
  vtkGetMacro(NumberOfOpeningVertices, int);

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkEyelidMotion();
  ~vtkEyelidMotion() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double MinimumTextureChange;
  int OpenNeighbours;
  bool StraightLid;
  bool AlongNormals = true;
  std::vector<std::vector<int>> ClosedEyeFrames;
  int NumberOfBlinks = 0;
  int NumberOfOpeningVertices = 0;
  std::string ErrorMessage;

private:
  vtkEyelidMotion(const vtkEyelidMotion&) = delete;
  void operator=(const vtkEyelidMotion&) = delete;
};

#endif
