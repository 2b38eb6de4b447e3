/**
 * @file ArticulateModelFiles.h
 * @brief The commands' reading and writing of models and meshes, each failure one CommandError.
 *
 * Glue over Model's readers and writers (vtkMorphableModelReader/Writer,
 * vtkFaceMeshReader, ModelFolder.h) for the commands that take a model or a
 * face and write a derived model: `identity-model`, `identity`, `complete`,
 * and the demo's report of the registration over the model's region.
 */
#ifndef ArticulateModelFiles_h
#define ArticulateModelFiles_h

#include "ArticulateCommandLine.h"

#include "vtkFaceMeshReader.h"
#include "vtkMorphableModelReader.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkAlgorithm;
class vtkPolyData;

namespace articulate
{
namespace cli
{
/// A model given as its folder or its .vtp, read; `what` names it in the error.
vtkSmartPointer<vtkMorphableModelReader> ReadModel(const std::string& model, const std::string& what);
/// A face mesh (OBJ, PLY, VTP), read.
vtkSmartPointer<vtkFaceMeshReader> ReadFace(const std::string& file);
/// A mesh as binary VTK XML (.vtp).
void WritePolyData(vtkPolyData* mesh, const std::string& file);
/// The model on `source`'s first output through vtkMorphableModelWriter.
void WriteModel(vtkAlgorithm* source, const std::string& file, const std::string& region, const std::string& commandLine);
/// The neutral face of a model folder as coefficients (ModelFolder.h), its note said.
std::vector<double> NeutralOf(const std::string& model, int components);
} // namespace cli
} // namespace articulate

#endif
