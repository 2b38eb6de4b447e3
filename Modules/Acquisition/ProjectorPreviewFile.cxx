#include "ProjectorPreviewFile.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateImageFiles.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkProjectorCoordinatePreview.h"
#include <vtksys/SystemTools.hxx>

#include <stdexcept>

namespace articulate
{
void CheckProjectorPreviewFile(const std::string& file)
{
  if (!HasExtension(file, ".png"))
  {
    throw std::invalid_argument(file + ": a preview must end in .png");
  }
  if (!vtksys::SystemTools::FileIsDirectory(ParentFolder(file)))
  {
    throw std::invalid_argument(file + ": the folder " + ParentFolder(file) + " does not exist");
  }
}

void WriteProjectorPreview(vtkImageData* decoded, const std::string& file)
{
  vtkNew<vtkProjectorCoordinatePreview> picture;
  QuietMessages(picture);
  picture->SetInputData(decoded);
  picture->Update();
  if (*picture->GetErrorMessage())
  {
    throw std::runtime_error(file + ": " + picture->GetErrorMessage());
  }
  WritePNGImage(picture->GetOutput(), file);
}
} // namespace articulate
