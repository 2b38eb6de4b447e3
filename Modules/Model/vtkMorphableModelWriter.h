/**
 * @class   vtkMorphableModelWriter
 * @brief   Writes a morphable model: the mean mesh with its components (`.vtp`) and a JSON side file.
 *
 * The `.vtp` is the model polydata of MorphableModel.h (VTK XML, binary, all
 * arrays double, so a model read back reconstructs exactly): ParaView shows
 * `MeanTexture`, `Region` and every component `PC01`... as a vector field on
 * the face. The side file (`model.json` beside `model.vtp`, format
 * `articulate-model`) holds what a reader of the model wants without VTK:
 * the number of components and vertices, variances, their cumulative share
 * of the region's variance (Eq. 5.5), singular values, the region, the
 * training frames, the expression vectors (name, array, peak frame, RMS)
 * and the provenance (corpus, command line, toolkit version). Both files are written to temporary names and renamed together:
 * a failed write leaves no half model.
 */
#ifndef vtkMorphableModelWriter_h
#define vtkMorphableModelWriter_h

#include "ArticulateModelModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // For std::string

class ARTICULATEMODEL_EXPORT vtkMorphableModelWriter : public vtkPolyDataAlgorithm
{
public:
  static vtkMorphableModelWriter* New();
  vtkTypeMacro(vtkMorphableModelWriter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The mean mesh's file (`.vtp`); the side file is the same name in `.json`.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// Provenance kept in the side file: what the region was (`mouth`, `face`
  /// or a file), the corpus and the command line that made the model.
  vtkSetStdStringFromCharMacro(RegionDescription);
  vtkGetCharFromStdStringMacro(RegionDescription);
  vtkSetStdStringFromCharMacro(Corpus);
  vtkGetCharFromStdStringMacro(Corpus);
  vtkSetStdStringFromCharMacro(CommandLine);
  vtkGetCharFromStdStringMacro(CommandLine);
  vtkSetStdStringFromCharMacro(MethodDescription);
  vtkGetCharFromStdStringMacro(MethodDescription);
  ///@}

  /// Writes the input model; false with ErrorMessage.
  bool Write();

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkMorphableModelWriter();
  ~vtkMorphableModelWriter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;

  std::string FileName;
  std::string RegionDescription = "mouth";
  std::string Corpus;
  std::string CommandLine;
  std::string MethodDescription;
  std::string ErrorMessage;

private:
  vtkMorphableModelWriter(const vtkMorphableModelWriter&) = delete;
  void operator=(const vtkMorphableModelWriter&) = delete;
};

#endif
