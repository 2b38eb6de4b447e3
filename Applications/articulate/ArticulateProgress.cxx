#include "ArticulateProgress.h"

#include "vtkObject.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"

#include <cmath>
#include <unistd.h>

namespace articulate
{
namespace cli
{
std::string FormatDuration(double seconds)
{
  const long s = static_cast<long>(std::lround(std::max(0.0, seconds)));
  char text[32];
  if (s >= 3600)
  {
    std::snprintf(text, sizeof(text), "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  }
  else
  {
    std::snprintf(text, sizeof(text), "%ld:%02ld", s / 60, s % 60);
  }
  return text;
}

ProgressReporter::ProgressReporter(const std::string& label, std::FILE* stream)
  : Label(label)
  , Stream(stream)
  , Terminal(::isatty(::fileno(stream)) == 1)
  , Start(std::chrono::steady_clock::now())
  , LastLine(Start)
{
}

ProgressReporter::~ProgressReporter()
{
  if (this->Observed && this->Callback)
  {
    this->Observed->RemoveObserver(this->Tag);
  }
  if (this->Callback)
  {
    this->Callback->Delete();
  }
  this->Finish();
}

void ProgressReporter::Observe(vtkObject* object)
{
  if (!this->Callback)
  {
    this->Callback = vtkCallbackCommand::New();
    this->Callback->SetCallback(&ProgressReporter::OnProgress);
    this->Callback->SetClientData(this);
  }
  if (this->Observed)
  {
    this->Observed->RemoveObserver(this->Tag);
  }
  this->Observed = object;
  this->Tag = object->AddObserver(vtkCommand::ProgressEvent, this->Callback);
}

void ProgressReporter::OnProgress(vtkObject*, unsigned long, void* clientData, void* callData)
{
  if (callData)
  {
    static_cast<ProgressReporter*>(clientData)->Report(*static_cast<double*>(callData));
  }
}

void ProgressReporter::Report(double fraction)
{
  fraction = std::min(1.0, std::max(0.0, fraction));
  if (fraction == this->LastFraction)
  {
    return;
  }
  this->LastFraction = fraction;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - this->Start).count();
  const std::string eta =
    fraction > 0 ? FormatDuration(elapsed * (1.0 - fraction) / fraction) : std::string("?");
  if (this->Terminal)
  {
    constexpr int width = 30;
    const int filled = static_cast<int>(fraction * width);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(width - filled), '-');
    std::fprintf(this->Stream, "\r%s [%s] %3d%% %s ETA %s ", this->Label.c_str(), bar.c_str(),
      static_cast<int>(fraction * 100), FormatDuration(elapsed).c_str(), eta.c_str());
    std::fflush(this->Stream);
    this->Finished = false;
    return;
  }
  const double sinceLine = std::chrono::duration<double>(now - this->LastLine).count();
  if (fraction >= 1.0 || this->LastPrinted < 0 || fraction - this->LastPrinted >= 0.1 ||
    sinceLine >= 5.0)
  {
    std::fprintf(this->Stream, "%s: %3d%% (elapsed %s, ETA %s)\n", this->Label.c_str(),
      static_cast<int>(fraction * 100), FormatDuration(elapsed).c_str(), eta.c_str());
    std::fflush(this->Stream);
    this->LastPrinted = fraction;
    this->LastLine = now;
  }
}

void ProgressReporter::Finish()
{
  if (this->Terminal && this->LastFraction >= 0 && !this->Finished)
  {
    std::fprintf(this->Stream, "\n");
  }
  this->Finished = true;
}
} // namespace cli
} // namespace articulate
