/**
 * @class   vtkMarkerTracker
 * @brief   Tracks the white make-up markers through a scan sequence (thesis 8.1).
 *
 * The input is a scan sequence (time steps of scan frames with `Texture`,
 * `Valid` and `Coordinates`, e.g. vtkScanSequenceReader). The markers are
 * found in the first frame automatically (white blobs above the local mean,
 * of a marker's size and shape) or given with AddInitialPosition, then
 * tracked frame to frame by template matching (Patch x Patch templates, a
 * Search x Search neighbourhood, the smallest sum of squared differences,
 * subpixel by a parabola); weak matches follow their neighbours (springs);
 * the trajectories are smoothed in time. The filter runs over every time step
 * of its input in one update (streaming: one frame in memory at a time).
 *
 * Output: a vtkTable with a row per frame and marker: `frame`, `time`,
 * `marker`, `rigid` (1 for the markers whose distances to the others vary
 * least over the sequence: forehead, nose bridge, temples), `u`, `v` (pixel,
 * VTK order), `x`, `y`, `z` (mm, camera frame; NaN where lost), `score` (mean
 * squared difference of the match), `weak`, `lost`. WriteMarkers writes it
 * in the markers.tsv form vtkRigidHeadAlignment reads.
 */
#ifndef vtkMarkerTracker_h
#define vtkMarkerTracker_h

#include "ArticulatePreprocessingModule.h" // For export macro
#include "vtkTableAlgorithm.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string
#include <vector> // For std::vector

class ARTICULATEPREPROCESSING_EXPORT vtkMarkerTracker : public vtkTableAlgorithm
{
public:
  static vtkMarkerTracker* New();
  vtkTypeMacro(vtkMarkerTracker, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Given marker positions in the first frame (pixels, VTK order) instead of
  /// the automatic detection.
  void AddInitialPosition(double u, double v);
  void RemoveAllInitialPositions();
  ///@}

  ///@{
  /// Grey levels above the local mean that make a marker pixel (default 40).
  vtkSetMacro(Contrast, double);
  vtkGetMacro(Contrast, double);
  ///@}
  ///@{
  /// Template side (default 10) and search neighbourhood side (default 20), pixels.
  vtkSetClampMacro(PatchSize, int, 3, 200);
  vtkGetMacro(PatchSize, int);
  vtkSetClampMacro(SearchSize, int, 3, 400);
  vtkGetMacro(SearchSize, int);
  ///@}
  ///@{
  /// Largest marker extent in pixels (default 24): larger white blobs are not markers.
  vtkSetClampMacro(MaximumExtent, int, 1, 10000);
  vtkGetMacro(MaximumExtent, int);
  ///@}
  ///@{
  /// Mean squared difference above which a match is weak (default 400).
  vtkSetMacro(WeakMatch, double);
  vtkGetMacro(WeakMatch, double);
  ///@}
  ///@{
  /// Passes of the [1 2 1] smoothing of the trajectories (default 1; 0: none).
  vtkSetClampMacro(SmoothingPasses, int, 0, 100);
  vtkGetMacro(SmoothingPasses, int);
  ///@}

  /// Writes the output in the markers.tsv form (atomically); false with ErrorMessage.
  bool WriteMarkers(const char* fileName);

  /// Markers found (or given) in the first frame; marker-frames lost.
  vtkGetMacro(NumberOfMarkers, int);
  vtkGetMacro(NumberOfLostPositions, int);
  /// The reason of the last failure, empty after a success.
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkMarkerTracker();
  ~vtkMarkerTracker() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::vector<double> InitialPositions;
  double Contrast = 40.0;
  int PatchSize = 10;
  int SearchSize = 20;
  int MaximumExtent = 24;
  double WeakMatch = 400.0;
  int SmoothingPasses = 1;
  int NumberOfMarkers = 0;
  int NumberOfLostPositions = 0;
  std::string ErrorMessage;

private:
  vtkMarkerTracker(const vtkMarkerTracker&) = delete;
  void operator=(const vtkMarkerTracker&) = delete;
  struct Run;
  std::unique_ptr<Run> Current;
};

#endif
