#include "ArticulateCommandLine.h"

#include <cerrno>
#include <fstream>
#include <iterator>
#include <cstdio>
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
    std::string what = e.what();
    // One line, whatever the message held.
    for (auto& c : what)
    {
      c = (c == '\n' || c == '\r') ? ' ' : c;
    }
    std::cout.flush();
    std::cerr << "articulate: error: " << what << std::endl;
    return 1;
  }
}

void SetVerbose(bool verbose)
{
  VerboseMode = verbose;
}

bool IsVerbose()
{
  return VerboseMode;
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
  std::string partial;
  std::size_t from = 0;
  while (from <= path.size())
  {
    const std::size_t slash = path.find('/', from);
    partial = path.substr(0, slash);
    from = slash == std::string::npos ? path.size() + 1 : slash + 1;
    if (partial.empty() || Exists(partial))
    {
      continue;
    }
    if (::mkdir(partial.c_str(), 0755) != 0 && errno != EEXIST)
    {
      throw CommandError(partial + ": cannot create the folder (" + std::strerror(errno) + ")");
    }
  }
  struct stat s;
  if (::stat(path.c_str(), &s) != 0 || !S_ISDIR(s.st_mode))
  {
    throw CommandError(path + ": not a folder");
  }
}
} // namespace cli
} // namespace articulate
