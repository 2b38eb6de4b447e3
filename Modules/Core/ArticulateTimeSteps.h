/**
 * @file ArticulateTimeSteps.h
 * @brief The time steps an algorithm's output publishes, and their sample period: what every consumer of a time series asks first.
 *
 * Header-only; not wrapped: a plain C++ helper of Core.
 */
#ifndef ArticulateTimeSteps_h
#define ArticulateTimeSteps_h

#include "vtkAlgorithm.h"
#include "vtkAlgorithmOutput.h"
#include "vtkInformation.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cmath>  // For std::abs
#include <vector> // For std::vector

namespace articulate
{
/// The TIME_STEPS of a pipeline information object (an input's, inside a request); empty when it has none.
inline std::vector<double> TimeStepsOf(vtkInformation* info)
{
  std::vector<double> times;
  if (info && info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
  {
    const double* steps = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    times.assign(steps, steps + info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  }
  return times;
}

/// The index of the step nearest to `time` (0 when there is none).
inline int NearestTimeStep(const std::vector<double>& times, double time)
{
  int nearest = 0;
  for (std::size_t k = 1; k < times.size(); ++k)
  {
    if (std::abs(times[k] - time) < std::abs(times[static_cast<std::size_t>(nearest)] - time))
    {
      nearest = static_cast<int>(k);
    }
  }
  return nearest;
}

/// The TIME_STEPS of a connection's producer (after UpdateInformation); empty when it publishes none.
inline std::vector<double> TimeStepsOf(vtkAlgorithmOutput* connection)
{
  std::vector<double> times;
  if (!connection)
  {
    return times;
  }
  vtkAlgorithm* producer = connection->GetProducer();
  producer->UpdateInformation();
  vtkInformation* info = producer->GetOutputInformation(connection->GetIndex());
  if (info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
  {
    const double* steps = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    times.assign(steps, steps + info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  }
  return times;
}

/// The steps' mean spacing (the last sample lasts as long as each before it); `single` for one step.
inline double SamplePeriodOf(const std::vector<double>& times, double single)
{
  return times.size() > 1 ? (times.back() - times.front()) / static_cast<double>(times.size() - 1) : single;
}
} // namespace articulate

#endif
