/**
 * @class   vtkCoarticulationFilter
 * @brief   Phoneme segments to the virtual actor's articulatory parameters over time.
 *
 * Input: a phoneme segment table (Start, End, Phoneme). Output: a table with
 * `Time` and one column per articulatory parameter (jaw_open, lip_open,
 * lip_spread, lip_round, upper_lip_raise, lower_lip_tuck, lip_press,
 * tongue_tip), sampled at SampleRate from the first segment's start to the
 * last one's end. Cohen-Massaro coarticulation; see CoarticulationModel.h.
 */
#ifndef vtkCoarticulationFilter_h
#define vtkCoarticulationFilter_h

#include "ArticulateSimulationModule.h" // For export macro
#include "vtkTableAlgorithm.h"

class ARTICULATESIMULATION_EXPORT vtkCoarticulationFilter : public vtkTableAlgorithm
{
public:
  static vtkCoarticulationFilter* New();
  vtkTypeMacro(vtkCoarticulationFilter, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Samples per second (default 200: the scanner camera's rate).
  vtkSetClampMacro(SampleRate, double, 1.0, 1e5);
  vtkGetMacro(SampleRate, double);
  ///@}
  ///@{
  /// Articulation strength (default 1; 0.5-1.5 is a plausible range of speakers).
  vtkSetClampMacro(Strength, double, 0.0, 2.0);
  vtkGetMacro(Strength, double);
  ///@}
  ///@{
  /// Per-phoneme target noise (default 0), and its seed (default 0).
  vtkSetClampMacro(Jitter, double, 0.0, 1.0);
  vtkGetMacro(Jitter, double);
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

protected:
  vtkCoarticulationFilter() = default;
  ~vtkCoarticulationFilter() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double SampleRate = 200.0;
  double Strength = 1.0;
  double Jitter = 0.0;
  unsigned int Seed = 0;

private:
  vtkCoarticulationFilter(const vtkCoarticulationFilter&) = delete;
  void operator=(const vtkCoarticulationFilter&) = delete;
};

#endif
