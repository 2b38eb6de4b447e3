/**
 * @file ArticulateFuzzing.h
 * @brief What every fuzz target of Testing/Fuzzing shares: its input as a file, and the rule for what counts as a bug.
 *
 * Each target defines LLVMFuzzerTestOneInput. Built with clang and
 * -DARTICULATE_FUZZING=ON it is a libFuzzer program (Utilities/fuzz.sh runs
 * them); otherwise it links FuzzReplay.cxx and replays the files of its
 * corpus folder, crash regressions included, as a ctest test.
 *
 * The readers are tried as the toolkit uses them: most read a file by name,
 * so the input is written to a file first. A reader that refuses the input
 * with an exception (one line: "FILE: reason") has done its job; a crash, a
 * sanitizer report, an exception of another kind, or a result that breaks the
 * reader's own promise (checked by each target, e.g. a round trip) is a bug.
 */
#ifndef ArticulateFuzzing_h
#define ArticulateFuzzing_h

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <unistd.h>

namespace articulate
{
namespace fuzzing
{
/// A folder of this process for its input files (under TMPDIR, else /tmp),
/// removed when the process ends.
inline const std::string& ScratchFolder()
{
  static const std::string folder = []
  {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/articulate-fuzz-XXXXXX";
    if (!::mkdtemp(&pattern[0]))
    {
      std::perror("articulate fuzzing: mkdtemp");
      std::abort();
    }
    static std::string removed;
    removed = pattern;
    std::atexit([] { std::system(("rm -rf '" + removed + "'").c_str()); });
    return pattern;
  }();
  return folder;
}

/// Writes the bytes to ScratchFolder()/name and returns the file's path.
inline std::string InputFile(const std::string& name, const std::uint8_t* data, std::size_t size)
{
  const std::string file = ScratchFolder() + "/" + name;
  std::FILE* out = std::fopen(file.c_str(), "wb");
  if (!out || (size && std::fwrite(data, 1, size, out) != size) || std::fclose(out) != 0)
  {
    std::perror(("articulate fuzzing: " + file).c_str());
    std::abort();
  }
  return file;
}

/// A broken promise of a reader: reported like a crash, so the fuzzer keeps the input.
[[noreturn]] inline void Broken(const std::string& what)
{
  std::fprintf(stderr, "articulate fuzzing: %s\n", what.c_str());
  std::abort();
}

/// Runs `read`; a std::runtime_error (a reader's refusal) is an answer, any
/// other exception a bug.
template <typename Read>
bool Accepted(Read&& read)
{
  try
  {
    read();
    return true;
  }
  catch (const std::runtime_error&)
  {
    return false;
  }
  catch (const std::exception& e)
  {
    Broken(std::string("an exception that is not a reader's refusal: ") + e.what());
  }
}
} // namespace fuzzing
} // namespace articulate

#endif
