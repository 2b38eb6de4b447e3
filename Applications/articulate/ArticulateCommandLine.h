/**
 * @file ArticulateCommandLine.h
 * @brief What every `articulate` command shares: errors, messages, files.
 *
 * A command throws on bad input; Run() turns the exception into one line
 * "articulate: error: WHAT" on stderr and exit status 1. Messages go to
 * stdout; Verbose() ones only with -v/--verbose.
 */
#ifndef ArticulateCommandLine_h
#define ArticulateCommandLine_h

#include <CLI/CLI.hpp> // For CLI::Validator

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

class vtkCorpusStage;

namespace CLI
{
class App;
}
class vtkObject;

namespace articulate
{
namespace cli
{
/// Bad input or a failed step: the message is the whole error line.
class CommandError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// A subcommand and what it does when it was chosen.
struct Command
{
  CLI::App* App;
  std::function<void()> Action;
};

/// Runs a command; returns the process exit status (0, or 1 after printing
/// the error line).
int Run(const std::function<void()>& command);

/**
 * Keeps a VTK object's errors and warnings (and those of its executive, for
 * an algorithm) off stderr: the command reports the object's own
 * ErrorMessage as its one error line instead. With -v, warnings are shown.
 * Per object, unlike vtkObject::GlobalWarningDisplayOff, which silences the
 * whole process.
 */
void ObserveErrors(vtkObject* object);

/// An option that must be a finite number >= minimum (CLI11's own range
/// checks let NaN through); `positive` asks for > minimum instead.
CLI::Validator FiniteNumber(double minimum, bool positive = false);

void SetVerbose(bool verbose);
bool IsVerbose();

/// A number with `digits` decimals, for the commands' reports.
std::string Fixed(double value, int digits = 4);

/// WIDTHxHEIGHT of a size option (each at least 1); CommandError
/// "OPTION 'TEXT' is not WIDTHxHEIGHT" otherwise.
void ParseSize(const std::string& text, int& width, int& height, const std::string& option = "--size");

/// Frame numbers in order as ranges: "3, 7-12, 20".
std::string FrameRanges(const std::vector<int>& frames);

/// A line on stdout.
void Say(const std::string& line);
/// A line on stdout with -v only.
void Verbose(const std::string& line);
/// A corpus stage's warnings (always) and notes (with --verbose), each line
/// after "[TAG] ".
void ReportStageMessages(vtkCorpusStage* stage, const std::string& tag);

/// Creates a folder and its parents; CommandError when it cannot.
void MakeDirectories(const std::string& path);
bool Exists(const std::string& path);

/// The whole content of a text file; CommandError when it cannot be read.
std::string ReadText(const std::string& path);

/// The sequence ids of CORPUS/corpus.json, in order; CommandError "CORPUS:
/// not a corpus (no corpus.json)" or the manifest's own error.
std::vector<std::string> CorpusSequenceIds(const std::string& corpus);
} // namespace cli
} // namespace articulate

#endif
