/**
 * @file ProcessPipe.h
 * @brief A program started with its standard input fed from us, without a shell (ffmpeg for the video, sphinxtrain's tools for speaker adaptation).
 *
 * The arguments go to execvp as they are, so that file names with spaces or
 * quotes need no escaping; the program's standard error is kept (in a
 * temporary file) so that a failure can say what the program said. Not
 * wrapped: a plain C++ helper of Export and Speech.
 */
#ifndef ProcessPipe_h
#define ProcessPipe_h

#include "ArticulateCoreModule.h" // For export macro

#include <cstddef> // For std::size_t
#include <string>  // For std::string
#include <vector>  // For std::vector

namespace articulate
{
class ARTICULATECORE_EXPORT ProcessPipe
{
public:
  /// Starts argv[0] (looked up on PATH); std::runtime_error when it cannot be started.
  explicit ProcessPipe(const std::vector<std::string>& argv);
  /// Kills the program if Finish was not called (an error on our side).
  ~ProcessPipe();
  ProcessPipe(const ProcessPipe&) = delete;
  ProcessPipe& operator=(const ProcessPipe&) = delete;

  /// Writes to the program's standard input; std::runtime_error (with what
  /// it said) when it has exited.
  void Write(const void* data, std::size_t size);
  /// Closes its input and waits; std::runtime_error with the last lines of
  /// its standard error when it exits with a failure.
  void Finish();

  /// Everything the program wrote to its standard output and error so far.
  std::string Output() const;

  /// True when `program` is found on PATH (or is a path to an executable).
  static bool Available(const std::string& program);

private:
  std::string Said() const;

  std::string Program;
  int Input = -1;
  int Process = -1;
  std::string ErrorFile;
};
} // namespace articulate

#endif
