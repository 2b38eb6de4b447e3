/**
 * @class   vtkMorphableModelReader
 * @brief   Reads a morphable model written by vtkMorphableModelWriter (`.vtp` + `.json`).
 *
 * The output is the model polydata of MorphableModel.h. The side file must
 * be there and agree with the mesh (format `articulate-model`, as many
 * components and vertices); a model whose files disagree (one replaced by
 * hand, say) is refused with the reason.
 */
#ifndef vtkMorphableModelReader_h
#define vtkMorphableModelReader_h

#include "ArticulateModelModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // For std::string

class ARTICULATEMODEL_EXPORT vtkMorphableModelReader : public vtkPolyDataAlgorithm
{
public:
  static vtkMorphableModelReader* New();
  vtkTypeMacro(vtkMorphableModelReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The mean mesh's file (`.vtp`); the side file is the same name in `.json`.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  /// After an update: the number of components, the region's description and
  /// the corpus the model was made from (from the side file).
  int GetNumberOfComponents() const { return this->Components; }
  vtkGetCharFromStdStringMacro(RegionDescription);
  vtkGetCharFromStdStringMacro(Corpus);

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkMorphableModelReader();
  ~vtkMorphableModelReader() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  std::string RegionDescription;
  std::string Corpus;
  int Components = 0;
  std::string ErrorMessage;

private:
  vtkMorphableModelReader(const vtkMorphableModelReader&) = delete;
  void operator=(const vtkMorphableModelReader&) = delete;
};

#endif
