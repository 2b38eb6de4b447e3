/**
 * @file ArticulateProgress.h
 * @brief Progress of VTK filters on the command line.
 *
 * A ProgressReporter observes vtkCommand::ProgressEvent of any vtkAlgorithm.
 * On a terminal it draws one self-updating bar with percentage, elapsed time
 * and ETA; otherwise (a log file, CI) it prints a plain line at every 10 % or
 * every 5 seconds, whichever comes first, so logs stay short but alive.
 */
#ifndef ArticulateProgress_h
#define ArticulateProgress_h

#include <chrono>
#include <cstdio>
#include <string>


class vtkCallbackCommand;
#include "vtkObject.h"      // For vtkWeakPointer<vtkObject>
#include "vtkWeakPointer.h" // For the observed algorithm

namespace articulate
{
namespace cli
{
class ProgressReporter
{
public:
  /// Reports on `stream` (stderr by default); a terminal gets the bar.
  explicit ProgressReporter(const std::string& label, std::FILE* stream = stderr);
  ~ProgressReporter();
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;

  /// Observes the algorithm's progress until this reporter is destroyed.
  void Observe(vtkObject* object);
  /// Reports a fraction in [0, 1] directly (for work that is not a filter).
  void Report(double fraction);
  /// Ends the bar (a newline on a terminal); called by the destructor.
  void Finish();


private:
  static void OnProgress(vtkObject*, unsigned long, void* clientData, void* callData);

  std::string Label;
  std::FILE* Stream;
  bool Terminal;
  bool Finished = false;
  double LastFraction = -1.0;
  double LastPrinted = -1.0;
  std::chrono::steady_clock::time_point Start;
  std::chrono::steady_clock::time_point LastLine;
  // Weak: the observed algorithm may be destroyed before the reporter.
  vtkWeakPointer<vtkObject> Observed;
  vtkCallbackCommand* Callback = nullptr;
  unsigned long Tag = 0;
};

/// "1:05" or "1:02:03".
std::string FormatDuration(double seconds);
} // namespace cli
} // namespace articulate

#endif
