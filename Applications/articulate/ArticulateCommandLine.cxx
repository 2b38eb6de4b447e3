#include "ArticulateCommandLine.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateAtomicFile.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkCorpusManifest.h"
#include "vtkCorpusStage.h"
#include "vtkNew.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <cstdio>
#include <sstream>
#include <cstring>
#include <iostream>
#include <sys/stat.h>

namespace articulate
{
namespace cli
{
namespace
{
bool VerboseMode = false;

std::string FormatNumber(double value)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}
}

int Run(const std::function<void()>& command)
{
  try
  {
    command();
    return 0;
  }
  catch (const std::exception& e)
  {
    // The outputs by their own names, not the temporary ones they were built under.
    std::string what = articulate::OutputNamesIn(e.what());
    // One line, whatever the message held.
    for (auto& c : what)
    {
      c = (c == '\n' || c == '\r') ? ' ' : c;
    }
    // A message that echoes a huge input value is cut: a line stays readable.
    constexpr std::size_t longestMessage = 400;
    if (what.size() > longestMessage)
    {
      what = what.substr(0, longestMessage) + "... (" + std::to_string(what.size() - longestMessage) + " more characters)";
    }
    std::cout.flush();
    std::cerr << "articulate: error: " << what << std::endl;
    return 1;
  }
}

namespace
{
void OnVTKMessage(vtkObject*, unsigned long event, void*, void* callData)
{
  if (event == vtkCommand::WarningEvent && VerboseMode && callData)
  {
    std::cerr << "articulate: vtk: " << static_cast<const char*>(callData) << std::endl;
  }
}
} // namespace

void ObserveErrors(vtkObject* object)
{
  vtkNew<vtkCallbackCommand> observer;
  observer->SetCallback(&OnVTKMessage);
  ObserveMessages(object, observer);
}

CLI::Validator FiniteNumber(double minimum, bool positive)
{
  const std::string what = std::string("a finite number ") + (positive ? "> " : ">= ") + FormatNumber(minimum);
  return CLI::Validator(
    [minimum, positive, what](std::string& text) -> std::string {
      char* end = nullptr;
      const double value = std::strtod(text.c_str(), &end);
      const bool ok = end != text.c_str() && *end == '\0' && std::isfinite(value) &&
        (positive ? value > minimum : value >= minimum);
      return ok ? std::string() : "'" + text.substr(0, 40) + "' is not " + what;
    },
    what);
}

void SetVerbose(bool verbose)
{
  VerboseMode = verbose;
}

bool IsVerbose()
{
  return VerboseMode;
}

std::string Fixed(double value, int digits)
{
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", digits, value);
  return text;
}

void ParseSize(const std::string& text, int& width, int& height, const std::string& option)
{
  char x = 0;
  std::istringstream size(text);
  std::string rest;
  if (!(size >> width >> x >> height) || x != 'x' || width < 1 || height < 1 || (size >> rest))
  {
    throw CommandError(option + " '" + text + "' is not WIDTHxHEIGHT");
  }
}

std::string FrameRanges(const std::vector<int>& frames)
{
  std::string out;
  for (std::size_t i = 0; i < frames.size();)
  {
    std::size_t j = i;
    while (j + 1 < frames.size() && frames[j + 1] == frames[j] + 1)
    {
      ++j;
    }
    out += (out.empty() ? "" : ", ") + std::to_string(frames[i]) + (j > i ? "-" + std::to_string(frames[j]) : "");
    i = j + 1;
  }
  return out;
}

void Say(const std::string& line)
{
  std::cout << line << "\n";
}

void Verbose(const std::string& line)
{
  if (VerboseMode)
  {
    std::cout << line << "\n";
  }
}

void ReportStageMessages(vtkCorpusStage* stage, const std::string& tag)
{
  for (int i = 0; i < stage->GetNumberOfWarnings(); ++i)
  {
    Say("[" + tag + "] " + stage->GetWarning(i));
  }
  for (int i = 0; i < stage->GetNumberOfNotes(); ++i)
  {
    Verbose("[" + tag + "] " + stage->GetNote(i));
  }
}

bool Exists(const std::string& path)
{
  struct stat s;
  return ::stat(path.c_str(), &s) == 0;
}

std::string ReadText(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw CommandError(path + ": cannot open the file");
  }
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void MakeDirectories(const std::string& path)
{
  try
  {
    articulate::MakeDirectories(path);
  }
  catch (const std::exception& e)
  {
    throw CommandError(e.what());
  }
}
std::vector<std::string> CorpusSequenceIds(const std::string& corpus)
{
  const std::string file = corpus + "/corpus.json";
  if (!Exists(file))
  {
    throw CommandError(corpus + ": not a corpus (no corpus.json)");
  }
  vtkNew<vtkCorpusManifest> manifest;
  if (!manifest->Read(file))
  {
    throw CommandError(manifest->GetErrorMessage());
  }
  std::vector<std::string> ids;
  for (int s = 0; s < manifest->GetNumberOfSequences(); ++s)
  {
    ids.push_back(manifest->GetSequenceId(s));
  }
  return ids;
}
} // namespace cli
} // namespace articulate
