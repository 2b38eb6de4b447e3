/**
 * @class   vtkCorpusPreprocessing
 * @brief   The clean-up of every scan sequence of a corpus (thesis 7.2-7.3): what `articulate preprocess` runs.
 *
 * For C++ and Python users alike. Each sequence of `CORPUS/corpus.json`
 * (its `sequences/<id>/scans.pvd`) runs, connected by ports, in the thesis's
 * order: vtkMouthCavityFilter (teeth and tongue removed, the mouth closed
 * with a concave surface, 7.3), vtkHoleFillFilter (7.2), vtkStripeSmoothingFilter
 * (the fringes' residue, 7.2), each of which can be switched off, into
 * vtkScanSequenceWriter: `preprocessed/<id>/scans.pvd` with the provenance of
 * ArticulateProvenance.h (every frame read, the settings). A frame that
 * cannot be read or cleaned is an error (left out it would shift every later
 * frame against the labels).
 *
 * Every sequence's scans are checked before any is cleaned, the corpus lock
 * is held while writing, and `preprocessed/` is written under a temporary
 * name and replaced as a whole once every sequence is done: a run cut short
 * leaves the old folder whole, never a mix of the two.
 */
#ifndef vtkCorpusPreprocessing_h
#define vtkCorpusPreprocessing_h

#include "ArticulatePreprocessingModule.h" // For export macro
#include "vtkCorpusStage.h"

#include <string> // For std::string
#include <vector> // For std::vector

class ARTICULATEPREPROCESSING_EXPORT vtkCorpusPreprocessing : public vtkCorpusStage
{
public:
  static vtkCorpusPreprocessing* New();
  vtkTypeMacro(vtkCorpusPreprocessing, vtkCorpusStage);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The mouth's region in pixels (I0, I1, J0, J1) for every sequence;
  /// default (0, -1, 0, -1): found from the lipstick in each frame.
  vtkSetVector4Macro(RegionOfInterest, int);
  vtkGetVector4Macro(RegionOfInterest, int);
  ///@}

  ///@{
  /// vtkMouthCavityFilter's edges (vtkMouthCavityFilter::EDGES_DEPTH = 0, the
  /// default, or EDGES_TEXTURE = 1), depth jump (default 3 mm) and the
  /// concave surface's depth (default 8 mm), clamped as the filter clamps them.
  vtkSetClampMacro(EdgeMode, int, 0, 1);
  vtkGetMacro(EdgeMode, int);
  vtkSetClampMacro(DepthJump, double, 0.0, 1e6);
  vtkGetMacro(DepthJump, double);
  vtkSetClampMacro(CavityDepth, double, 0.0, 100.0);
  vtkGetMacro(CavityDepth, double);
  ///@}

  ///@{
  /// vtkMouthCavityFilter's tests of the decoder's reliability in decoded
  /// frames: the largest fringe residual and the least modulation (a share of
  /// the region's median) a pixel of the mouth's region keeps; 0 turns a
  /// test off. The defaults are the filter's (0.2 each).
  vtkSetClampMacro(MaximumFringeResidual, double, 0.0, 10.0);
  vtkGetMacro(MaximumFringeResidual, double);
  vtkSetClampMacro(MinimumRelativeModulation, double, 0.0, 1.0);
  vtkGetMacro(MinimumRelativeModulation, double);
  ///@}

  ///@{
  /// The largest hole filled, in pixels (default 5000; 0: any).
  vtkSetClampMacro(MaximumHoleSize, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(MaximumHoleSize, vtkIdType);
  ///@}

  ///@{
  /// How holes are filled: vtkHoleFillFilter::BIHARMONIC (the default) or
  /// DERIVATIVE_SMOOTHING (the thesis's), with the filter's other defaults.
  vtkSetClampMacro(HoleFillMethod, int, 0, 1);
  vtkGetMacro(HoleFillMethod, int);
  ///@}

  ///@{
  /// The three steps (each on by default).
  vtkSetMacro(MouthRemoval, bool);
  vtkGetMacro(MouthRemoval, bool);
  vtkBooleanMacro(MouthRemoval, bool);
  vtkSetMacro(HoleFilling, bool);
  vtkGetMacro(HoleFilling, bool);
  vtkBooleanMacro(HoleFilling, bool);
  vtkSetMacro(StripeSmoothing, bool);
  vtkGetMacro(StripeSmoothing, bool);
  vtkBooleanMacro(StripeSmoothing, bool);
  ///@}

  /// Cleans and writes; false with ErrorMessage. ProgressEvent over the
  /// whole corpus.
  bool Run();

  ///@{
  /// After Run: the sequences written, and what the user should hear ("ID:
  /// text": a filter's message, a frame left out) and may want to (the mouth
  /// region each sequence used).
  int GetNumberOfSequences() const { return static_cast<int>(this->Sequences.size()); }
  std::string GetSequence(int i) const { return this->Sequences.at(static_cast<std::size_t>(i)); }
  ///@}

protected:
  vtkCorpusPreprocessing();
  ~vtkCorpusPreprocessing() override = default;

  int RegionOfInterest[4] = { 0, -1, 0, -1 };
  int EdgeMode = 0;
  double DepthJump = 3.0;
  double CavityDepth = 8.0;
  double MaximumFringeResidual = 0.0;     ///< the filter's, set by the constructor
  double MinimumRelativeModulation = 0.0; ///< the filter's, set by the constructor
  vtkIdType MaximumHoleSize = 5000;
  int HoleFillMethod = 1; // vtkHoleFillFilter::BIHARMONIC
  bool MouthRemoval = true;
  bool HoleFilling = true;
  bool StripeSmoothing = true;
  std::vector<std::string> Sequences;

private:
  vtkCorpusPreprocessing(const vtkCorpusPreprocessing&) = delete;
  void operator=(const vtkCorpusPreprocessing&) = delete;
};

#endif
