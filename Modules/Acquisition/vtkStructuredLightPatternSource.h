/**
 * @class   vtkStructuredLightPatternSource
 * @brief   The projector's patterns of a structured-light schedule, as time steps.
 *
 * Each time step is one projector image (thesis 3.2): a Gray-code bit plane,
 * a phase-shifted sinusoid, or a white, black or texture frame, as a pattern
 * description lists them (StructuredLightDecoding.h). Without a
 * DescriptionFileName the source shows the thesis scanner's schedule
 * (MakeThesisSchedule): 3 Gray bits and 4 sinusoids during the still start,
 * then NumberOfCycles cycles of 4 sinusoids and a texture frame. Time step i
 * is at i / ImageRate seconds (200 Hz: one 3D frame per 5 images = 40 Hz).
 *
 * Output: `vtkImageData` of the projector's size, row 0 at the top of the
 * projector image stored as VTK row Height - 1 (upright), unsigned char
 * scalars `Pattern`; field data `PatternIndex`, `PatternFrame` (the 3D frame
 * the image belongs to) and `PatternKind`. The simulator renders camera
 * images with it and the capture tool drives a projector with it.
 */
#ifndef vtkStructuredLightPatternSource_h
#define vtkStructuredLightPatternSource_h

#include "ArticulateAcquisitionModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string

namespace articulate
{
struct PatternDescription;
}

class ARTICULATEACQUISITION_EXPORT vtkStructuredLightPatternSource : public vtkImageAlgorithm
{
public:
  static vtkStructuredLightPatternSource* New();
  vtkTypeMacro(vtkStructuredLightPatternSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// A pattern description to show; empty (default): the thesis schedule.
  vtkSetStdStringFromCharMacro(DescriptionFileName);
  vtkGetCharFromStdStringMacro(DescriptionFileName);
  ///@}

  ///@{
  /// The thesis schedule's projector (default 1024 x 768, the virtual scanner's).
  vtkSetVector2Macro(ProjectorSize, int);
  vtkGetVector2Macro(ProjectorSize, int);
  ///@}

  ///@{
  /// The thesis schedule's coded axis: 0 columns (x, default), 1 rows (y).
  vtkSetClampMacro(CodedAxis, int, 0, 1);
  vtkGetMacro(CodedAxis, int);
  ///@}

  ///@{
  /// The thesis schedule's fringe period in projector pixels (default 128:
  /// 3 Gray bits cover 8 periods = 1024 columns).
  vtkSetClampMacro(Period, double, 3.0, 1e6);
  vtkGetMacro(Period, double);
  ///@}

  ///@{
  /// The thesis schedule's number of 5-image cycles after the still start (default 40).
  vtkSetClampMacro(NumberOfCycles, int, 0, 10000000);
  vtkGetMacro(NumberOfCycles, int);
  ///@}

  ///@{
  /// Projector images per second (default 200, the thesis's camera rate).
  vtkSetClampMacro(ImageRate, double, 1e-3, 1e6);
  vtkGetMacro(ImageRate, double);
  ///@}

  /// The description shown (after UpdateInformation); nullptr before or after a failure.
  const articulate::PatternDescription* GetDescription() const { return this->Description.get(); }

  /// Number of patterns (time steps), after UpdateInformation.
  int GetNumberOfPatterns() const;

  /// "FILE: reason" of the last failure, empty after a success.
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkStructuredLightPatternSource();
  ~vtkStructuredLightPatternSource() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string DescriptionFileName;
  int ProjectorSize[2] = { 1024, 768 };
  int CodedAxis = 0;
  double Period = 128.0;
  int NumberOfCycles = 40;
  double ImageRate = 200.0;
  std::string ErrorMessage;
  std::unique_ptr<articulate::PatternDescription> Description;

private:
  vtkStructuredLightPatternSource(const vtkStructuredLightPatternSource&) = delete;
  void operator=(const vtkStructuredLightPatternSource&) = delete;
};

#endif
