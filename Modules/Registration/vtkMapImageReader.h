/**
 * @class   vtkMapImageReader
 * @brief   Reads what an optical flow is estimated on: a map (.vti) or any 2D image VTK reads.
 *
 * A `.vti` (a cylindrical map of vtkCylindricalProjection, with `Radius`,
 * `Texture`, `Valid`), or a PNG, JPEG, TIFF, PNM or BMP image (its scalars).
 * PNG files are checked before VTK's reader sees them (ArticulateImageFiles.h:
 * a truncated or damaged one would crash it). A missing file, a file no
 * reader takes, an empty or damaged image and a volume are errors naming the
 * file (ErrorMessage; the output is empty). What `articulate flow` reads.
 */
#ifndef vtkMapImageReader_h
#define vtkMapImageReader_h

#include "ArticulateRegistrationModule.h" // For export macro
#include "vtkImageAlgorithm.h"
#include "vtkSmartPointer.h" // For vtkSmartPointer

#include <string> // For std::string

class vtkImageData;

class ARTICULATEREGISTRATION_EXPORT vtkMapImageReader : public vtkImageAlgorithm
{
public:
  static vtkMapImageReader* New();
  vtkTypeMacro(vtkMapImageReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkMapImageReader();
  ~vtkMapImageReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  std::string ErrorMessage;
  vtkSmartPointer<vtkImageData> Image; ///< read once per FileName
  vtkMTimeType ReadTime = 0;

private:
  vtkMapImageReader(const vtkMapImageReader&) = delete;
  void operator=(const vtkMapImageReader&) = delete;
};

#endif
