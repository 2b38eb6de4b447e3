/**
 * @class   vtkGLTFAnimationReader
 * @brief   Reads a morph-target animation (.glb): the face at a time, and the weight trajectory.
 *
 * Reads what vtkGLTFAnimationWriter writes, and any binary glTF of one
 * indexed triangle mesh with morph targets and a weight animation
 * (gltf::Decode). Output 0 is the mesh at the requested time, in the file's
 * vertex coordinates (for our files the corpus's millimetres and camera
 * frame; the node's transform is not applied) with the weights interpolated
 * linearly between keyframes as glTF players do; it publishes the keyframe
 * times as TIME_STEPS. Output 1 is a table `Time`, `a1`...`aK`: the
 * weights times the `coefficientScale` of our files (so a_k of the model;
 * a keyed expression's target after them is a column of its own name,
 * `Expression_<name>`, holding its weight),
 * the weights themselves for other files. ErrorMessage names what is wrong
 * with a file that is not read.
 */
#ifndef vtkGLTFAnimationReader_h
#define vtkGLTFAnimationReader_h

#include "ArticulateExportModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string
#include <vector> // For std::vector

namespace articulate
{
namespace gltf
{
struct MorphAnimation;
}
}

class ARTICULATEEXPORT_EXPORT vtkGLTFAnimationReader : public vtkPolyDataAlgorithm
{
public:
  static vtkGLTFAnimationReader* New();
  vtkTypeMacro(vtkGLTFAnimationReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  /// After an update: morph targets, keyframes, the file's generator and the node's transform.
  int GetNumberOfTargets() const;
  int GetNumberOfKeyframes() const;
  vtkGetCharFromStdStringMacro(Generator);
  /// The node's 4 x 4 transform, row by row (identity when the file has none).
  void GetNodeMatrix(double matrix[16]) const;
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkGLTFAnimationReader();
  ~vtkGLTFAnimationReader() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  std::string Generator;
  std::string ErrorMessage;
  std::unique_ptr<articulate::gltf::MorphAnimation> Animation;
  std::vector<double> Scale;
  std::size_t Components = 0; ///< targets that are the model's components (a1...aK)

private:
  vtkGLTFAnimationReader(const vtkGLTFAnimationReader&) = delete;
  void operator=(const vtkGLTFAnimationReader&) = delete;
};

#endif
