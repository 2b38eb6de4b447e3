/**
 * @class   vtkMouthCavityFilter
 * @brief   Removes the teeth and tongue from scan frames and fills the mouth with a concave surface (thesis 7.3).
 *
 * The scanner's teeth and tongue are garbage (thesis 7.1). In a region of
 * interest that encloses the mouth over the whole sequence, edges are taken
 * from the `Valid` mask and from depth jumps of more than DepthJump mm
 * between neighbours (EDGES_DEPTH, the thesis's first corpus) or from texture
 * brighter than TextureThreshold (EDGES_TEXTURE: the white lipstick of its
 * second corpus); they are dilated (DilatePatch, DilatePasses) and eroded
 * without degeneration (ErodePatch, ErodePasses; Fig. 7.8) and merged with the
 * source edges. The region of interest falls apart into regions between the
 * edges (two-pass labelling with a union-find, Algorithms 1-3); all but the
 * largest, the skin and lips, are removed, and the removed pixels with the
 * invalid ones they touch inside the region of interest get a concave
 * surface meeting the inner border of the lips, up to CavityDepth mm deep
 * (FillCavity). In decoded frames the pixels of the region the decoder found
 * unreliable are edges no region takes back, so they go too: a
 * `FringeResidual` over MaximumFringeResidual (the lips' rim over the
 * cavity, moving between the fringe images) and a `Modulation` under
 * MinimumRelativeModulation of the region's median (the dark inside). Output arrays: `Valid` (1 on the cavity surface), `Removed`
 * (the data taken out), `MouthCavity` (the surface put in).
 *
 * RegionOfInterest (i0, i1, j0, j1, VTK pixel indices, inclusive) is the
 * user's; left at its default (i1 < 0) it is found in every frame
 * (TrackRegion, default on: it follows the mouth as it opens), or, with
 * TrackRegion off, in the first frame after a change of the filter and kept: the lipstick's bright blobs in the lower middle of
 * the face (bright against their neighbourhood, wider than a tenth of the
 * face: not the markers), grown by a third of their width on the left and
 * right and a quarter above and below (GetUsedRegionOfInterest).
 */
#ifndef vtkMouthCavityFilter_h
#define vtkMouthCavityFilter_h

#include "ArticulatePreprocessingModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <string> // For std::string

class ARTICULATEPREPROCESSING_EXPORT vtkMouthCavityFilter : public vtkImageAlgorithm
{
public:
  static vtkMouthCavityFilter* New();
  vtkTypeMacro(vtkMouthCavityFilter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// i0, i1, j0, j1 of the mouth's region (default 0, -1, 0, -1: found automatically).
  vtkSetVector4Macro(RegionOfInterest, int);
  vtkGetVector4Macro(RegionOfInterest, int);
  ///@}

  ///@{
  /// Find the automatic region in every frame (default on) rather than once.
  vtkSetMacro(TrackRegion, bool);
  vtkGetMacro(TrackRegion, bool);
  vtkBooleanMacro(TrackRegion, bool);
  ///@}

  /// The region used by the last update.
  vtkGetVector4Macro(UsedRegionOfInterest, int);

  enum EdgeModes
  {
    EDGES_DEPTH = 0,
    EDGES_TEXTURE = 1
  };
  ///@{
  /// Edges from depth jumps (default) or from bright texture.
  vtkSetClampMacro(EdgeMode, int, EDGES_DEPTH, EDGES_TEXTURE);
  vtkGetMacro(EdgeMode, int);
  ///@}

  ///@{
  /// Depth difference between neighbours that makes an edge, mm (default 3).
  vtkSetClampMacro(DepthJump, double, 0.0, 1e6);
  vtkGetMacro(DepthJump, double);
  ///@}

  ///@{
  /// Texture at or above which a pixel is an edge (EDGES_TEXTURE) and which
  /// the automatic region looks for; 0 (default): 1.3 times the face's median.
  vtkSetClampMacro(TextureThreshold, double, 0.0, 1e6);
  vtkGetMacro(TextureThreshold, double);
  ///@}

  ///@{
  /// Dilation patch and passes (default 5 x 5, one pass: the thesis's).
  vtkSetClampMacro(DilatePatch, int, 1, 9);
  vtkGetMacro(DilatePatch, int);
  vtkSetClampMacro(DilatePasses, int, 0, 10);
  vtkGetMacro(DilatePasses, int);
  ///@}

  ///@{
  /// Erosion patch and passes (default 5 x 5, two passes).
  vtkSetClampMacro(ErodePatch, int, 3, 9);
  vtkGetMacro(ErodePatch, int);
  vtkSetClampMacro(ErodePasses, int, 0, 10);
  vtkGetMacro(ErodePasses, int);
  ///@}

  ///@{
  /// The decoder's reliability (MouthOptions::MinimumRelativeModulation):
  /// pixels of the region whose `Modulation` (the array vtkPhaseShiftReader
  /// writes; frames without it are not affected) is below this share of the
  /// region's median are removed (default 0.2; 0 turns it off).
  vtkSetClampMacro(MinimumRelativeModulation, double, 0.0, 1.0);
  vtkGetMacro(MinimumRelativeModulation, double);
  /// The decoder's fringe residual (MouthOptions::MaximumFringeResidual):
  /// pixels of the region whose `FringeResidual` (vtkPhaseShiftReader's, the
  /// second harmonic over the fringe) is above this are removed (default
  /// 0.2; 0 turns it off). Both defaults were chosen on the preprocessing
  /// benchmark and held on a held-out actor (BENCHMARKS.md).
  vtkSetClampMacro(MaximumFringeResidual, double, 0.0, 10.0);
  vtkGetMacro(MaximumFringeResidual, double);
  /// Where the region is found from the lipstick: the lip blobs extended
  /// over the pixels joined to them this many times as bright as their
  /// neighbourhood (LipstickSearchOptions::WeakBrightRatio, 1.1; 0: off).
  vtkSetClampMacro(WeakLipstickRatio, double, 0.0, 10.0);
  vtkGetMacro(WeakLipstickRatio, double);
  ///@}

  ///@{
  /// Depth of the concave surface in the middle of the cavity, mm (default 8).
  vtkSetClampMacro(CavityDepth, double, 0.0, 100.0);
  vtkGetMacro(CavityDepth, double);
  ///@}

  /// Pixels removed by the last update.
  vtkGetMacro(NumberOfRemovedPixels, vtkIdType);

  /// The reason of the last failure, empty after a success.
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkMouthCavityFilter() = default;
  ~vtkMouthCavityFilter() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int RegionOfInterest[4] = { 0, -1, 0, -1 };
  int UsedRegionOfInterest[4] = { 0, -1, 0, -1 };
  vtkMTimeType RegionTime = 0; ///< the filter's MTime when the automatic region was found
  int EdgeMode = EDGES_DEPTH;
  bool TrackRegion = true;
  double DepthJump = 3.0;
  double TextureThreshold = 0.0;
  int DilatePatch = 5, DilatePasses = 1;
  int ErodePatch = 5, ErodePasses = 2;
  double CavityDepth = 8.0;
  double MinimumRelativeModulation = 0.2;
  double MaximumFringeResidual = 0.2;
  double WeakLipstickRatio = 1.1;
  vtkIdType NumberOfRemovedPixels = 0;
  std::string ErrorMessage;

private:
  vtkMouthCavityFilter(const vtkMouthCavityFilter&) = delete;
  void operator=(const vtkMouthCavityFilter&) = delete;
};

#endif
