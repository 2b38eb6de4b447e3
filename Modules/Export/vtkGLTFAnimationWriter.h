/**
 * @class   vtkGLTFAnimationWriter
 * @brief   Writes a morphable model and a coefficient trajectory as a glTF 2.0 morph-target animation (.glb).
 *
 * Input 0 is the model polydata (vtkMorphableModelReader, vtkWeightedPCA);
 * input 1, optional, a coefficient table with `Time` and `a1`...`aN` (a
 * synthesized `trajectory.tsv`, or the model's `coefficients.tsv` with
 * SequenceId to play a recorded sequence). The file holds the model's mean
 * face (thesis Eq. 8.15's mean) as the mesh, its first NumberOfComponents
 * components as morph targets and the trajectory as the weight animation, so
 * that a viewer's face at time t is exactly s(t) = mean + sum_k a_k(t) u_k,
 * linear between the samples (up to 32-bit floats):
 *
 * - target k (named `PC01`, ...) is one standard deviation of component k,
 *   sigma_k u_k, so that weights are a_k / sigma_k, mostly within +-3 (what
 *   animation tools expect of a morph weight); `extras.articulate` of the
 *   node lists the sigma_k, the units and the duration, from which
 *   vtkGLTFAnimationReader gives back a_k;
 * - the vertices stay in the corpus's millimetres and camera frame; the
 *   node's transform turns them into glTF's metres, y up and the face looking
 *   along +z (a half turn about x, a scale of UnitScale, the mean face's
 *   centre at the origin), so that Blender, three.js and game engines show an
 *   upright face of real size;
 * - per-vertex normals of the mean face, and of each target the change of
 *   the normals it causes; the mean texture (grey, sRGB) as linear COLOR_0;
 * - the animation starts at 0 (players do): the trajectory's times less
 *   its first (`timeOrigin` in the extras); Duration (e.g. the audio's),
 *   counted from there, longer than the trajectory holds its last face to
 *   that time.
 *
 * Expression keyframes (AddExpressionKeyframe, as vtkModelReconstruction
 * and `synthesize --expression` take them: thesis 12.2) add one morph target
 * per keyed expression, `Expression_<name>`, its vector at weight 1 (thesis
 * 8.5), after the components, with its weight curve sampled at the
 * trajectory's times (KeyframeWeight: linear between keys, held outside
 * them); `extras.articulate.expressions` lists their names.
 *
 * Blinks (AddBlink, as `synthesize` writes them to eyes.tsv: thesis 12.2)
 * add the model's eyelid motion (vtkEyelidMotion) as 4 morph targets
 * `Eyelid_1`...`Eyelid_4`, the lid at closures 1/4, 1/2, 3/4 and 1, each the
 * change from the one before in positions, normals and colours (COLOR_0
 * morph targets, which three.js plays), weighted so that the face is exact
 * at those closures and linear between; `extras.articulate.eyelids` and
 * `blinks` say so. The gaze (a texture displacement) is not in the file.
 *
 * The file appears whole or not at all. Write() returns false with
 * ErrorMessage on a model or table that does not fit.
 */
#ifndef vtkGLTFAnimationWriter_h
#define vtkGLTFAnimationWriter_h

#include "ArticulateExportModule.h" // For export macro
#include "vtkAlgorithm.h"

#include "ExpressionVector.h" // For articulate::ExpressionCurves

#include <map>     // For std::map
#include <string>  // For std::string
#include <utility> // For std::pair
#include <vector>  // For std::vector

class ARTICULATEEXPORT_EXPORT vtkGLTFAnimationWriter : public vtkAlgorithm
{
public:
  static vtkGLTFAnimationWriter* New();
  vtkTypeMacro(vtkGLTFAnimationWriter, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetModelConnection(vtkAlgorithmOutput* model) { this->SetInputConnection(0, model); }
  void SetCoefficientsConnection(vtkAlgorithmOutput* table) { this->SetInputConnection(1, table); }

  ///@{
  /// The .glb file to write.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// Morph targets: the model's first this many components (default 0: all of them).
  vtkSetClampMacro(NumberOfComponents, int, 0, 1000);
  vtkGetMacro(NumberOfComponents, int);
  ///@}

  ///@{
  /// The coefficient table's sequence to play (default empty: every row).
  vtkSetStdStringFromCharMacro(SequenceId);
  vtkGetCharFromStdStringMacro(SequenceId);
  ///@}

  ///@{
  /// The animation's length in seconds (default 0: the trajectory's last time).
  vtkSetClampMacro(Duration, double, 0.0, 1e6);
  vtkGetMacro(Duration, double);
  ///@}

  ///@{
  /// Metres per unit of the model (default 0.001: millimetres; glTF's unit is the metre).
  vtkSetClampMacro(UnitScale, double, 1e-9, 1e9);
  vtkGetMacro(UnitScale, double);
  ///@}

  ///@{
  /// A key of an expression's weight curve (seconds on the trajectory's
  /// clock); the model must hold the expression's vector.
  void AddExpressionKeyframe(const char* expression, double time, double weight);
  void RemoveAllExpressionKeyframes();
  ///@}

  ///@{
  /// Blinks starting at these times (seconds on the trajectory's clock); the model must hold an eyelid motion.
  void AddBlink(double start);
  void RemoveAllBlinks();
  ///@}

  /// Writes the file; false with ErrorMessage.
  bool Write();
  vtkGetCharFromStdStringMacro(ErrorMessage);

  /// The number of morph targets and keyframes last written.
  vtkGetMacro(NumberOfTargets, int);
  vtkGetMacro(NumberOfKeyframes, int);

protected:
  vtkGLTFAnimationWriter();
  ~vtkGLTFAnimationWriter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;

  std::string FileName;
  articulate::ExpressionCurves Expressions;
  std::vector<double> Blinks;
  int NumberOfComponents = 0;
  std::string SequenceId;
  double Duration = 0.0;
  double UnitScale = 0.001;
  std::string ErrorMessage;
  int NumberOfTargets = 0;
  int NumberOfKeyframes = 0;

private:
  vtkGLTFAnimationWriter(const vtkGLTFAnimationWriter&) = delete;
  void operator=(const vtkGLTFAnimationWriter&) = delete;
};

#endif
