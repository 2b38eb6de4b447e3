#include "ArticulateAtomicFile.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <regex>
#include <stdexcept>

#include <climits>
#include <cstdlib>

#include <dirent.h>
#include <sys/stat.h>
#include <csignal>
#include <vector>

#include <unistd.h>

namespace articulate
{
namespace
{
std::atomic<unsigned> TemporaryCounter{ 0 };

std::string UniqueSuffix()
{
  return std::to_string(::getpid()) + "-" + std::to_string(TemporaryCounter++);
}

std::string HiddenSibling(const std::string& target, const std::string& tag)
{
  std::string trimmed = target;
  while (trimmed.size() > 1 && trimmed.back() == '/')
  {
    trimmed.pop_back();
  }
  const std::size_t slash = trimmed.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "" : trimmed.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? trimmed : trimmed.substr(slash + 1);
  return folder + "." + name + "." + tag + "-" + UniqueSuffix();
}

bool IsFolder(const std::string& path)
{
  struct stat s;
  return ::stat(path.c_str(), &s) == 0 && S_ISDIR(s.st_mode);
}

bool IsEmptyFolder(const std::string& path)
{
  DIR* d = ::opendir(path.c_str());
  if (!d)
  {
    return false;
  }
  bool empty = true;
  while (dirent* e = ::readdir(d))
  {
    const std::string name = e->d_name;
    if (name != "." && name != "..")
    {
      empty = false;
      break;
    }
  }
  ::closedir(d);
  return empty;
}

// An absolute path with `.`, `..` and symbolic links resolved as far as the
// path exists; the part that does not exist yet is appended as written.
std::string ResolvedPath(const std::string& path)
{
  std::string head = path.empty() ? "." : path;
  std::string tail;
  while (true)
  {
    char resolved[PATH_MAX];
    if (::realpath(head.c_str(), resolved))
    {
      std::string full = resolved;
      if (!tail.empty())
      {
        full += (full == "/" ? "" : "/") + tail;
      }
      return full;
    }
    const std::size_t slash = head.find_last_of('/');
    const std::string last = slash == std::string::npos ? head : head.substr(slash + 1);
    tail = tail.empty() ? last : last + "/" + tail;
    if (slash == std::string::npos)
    {
      head = ".";
    }
    else if (slash == 0)
    {
      head = "/";
    }
    else
    {
      head = head.substr(0, slash);
    }
  }
}
} // namespace

const char* const OutputFolderMark = ".articulate-output";

AtomicFile::AtomicFile(const std::string& target)
  : Target(target)
{
  const std::size_t slash = target.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "" : target.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? target : target.substr(slash + 1);
  this->Temporary = folder + "." + name + ".part-" + UniqueSuffix();
}

AtomicFile::~AtomicFile()
{
  if (!this->Committed)
  {
    std::remove(this->Temporary.c_str());
  }
}

void AtomicFile::Commit()
{
  if (std::rename(this->Temporary.c_str(), this->Target.c_str()) != 0)
  {
    const int error = errno;
    throw std::runtime_error(this->Target + ": cannot write (" + std::strerror(error) + ")");
  }
  this->Committed = true;
}

namespace
{
std::string WithoutTrailingSlashes(std::string path)
{
  while (path.size() > 1 && path.back() == '/')
  {
    path.pop_back();
  }
  return path;
}
} // namespace

std::string ParentFolder(const std::string& path)
{
  const std::string p = WithoutTrailingSlashes(path);
  const std::size_t slash = p.rfind('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : p.substr(0, slash);
}

bool HasExtension(const std::string& path, const std::string& extension)
{
  return path.size() > extension.size() && path.compare(path.size() - extension.size(), extension.size(), extension) == 0;
}

std::string LastPathPart(const std::string& path)
{
  const std::string p = WithoutTrailingSlashes(path);
  const std::size_t slash = p.rfind('/');
  return slash == std::string::npos ? p : p.substr(slash + 1);
}

void MakeDirectories(const std::string& path)
{
  std::size_t from = 0;
  while (from <= path.size())
  {
    const std::size_t slash = path.find('/', from);
    const std::string partial = path.substr(0, slash);
    from = slash == std::string::npos ? path.size() + 1 : slash + 1;
    struct stat s;
    if (partial.empty() || ::stat(partial.c_str(), &s) == 0)
    {
      continue;
    }
    if (::mkdir(partial.c_str(), 0755) != 0 && errno != EEXIST)
    {
      const int error = errno;
      throw std::runtime_error(partial + ": cannot create the folder (" + std::strerror(error) + ")");
    }
  }
  struct stat s;
  if (::stat(path.c_str(), &s) != 0 || !S_ISDIR(s.st_mode))
  {
    throw std::runtime_error(path + ": not a folder");
  }
}

void RemoveDirectory(const std::string& path)
{
  if (DIR* d = ::opendir(path.c_str()))
  {
    while (dirent* e = ::readdir(d))
    {
      const std::string name = e->d_name;
      if (name == "." || name == "..")
      {
        continue;
      }
      const std::string child = path + "/" + name;
      struct stat s;
      if (::lstat(child.c_str(), &s) == 0 && S_ISDIR(s.st_mode))
      {
        RemoveDirectory(child);
      }
      else
      {
        std::remove(child.c_str());
      }
    }
    ::closedir(d);
    ::rmdir(path.c_str());
  }
}

void MakeOutputFolder(const std::string& path, const std::string& writer)
{
  MakeDirectories(path);
  std::ofstream mark(path + "/" + OutputFolderMark);
  mark << "{\"writer\": \"" << writer << "\"}\n";
  if (!mark.flush())
  {
    throw std::runtime_error(path + ": cannot write (disk full?)");
  }
}

namespace
{
// Inside a corpus's stage folders (`<corpus>/sequences/...`, `truth`,
// `preprocessed`, `registered`, `model`, the corpus holding our corpus.json)
// everything is the toolkit's, also from versions that did not mark folders.
bool InCorpusStage(const std::string& path)
{
  std::string folder = ResolvedPath(path);
  while (folder.size() > 1)
  {
    const std::size_t slash = folder.find_last_of('/');
    if (slash == std::string::npos)
    {
      return false;
    }
    const std::string parent = slash == 0 ? "/" : folder.substr(0, slash);
    const std::string name = folder.substr(slash + 1);
    struct stat s;
    if ((name == "sequences" || name == "truth" || name == "preprocessed" || name == "registered" || name == "model" ||
         name == "analysis") &&
      folder != ResolvedPath(path) && ::stat((parent + "/corpus.json").c_str(), &s) == 0)
    {
      return true;
    }
    folder = parent;
  }
  return false;
}
} // namespace

bool IsOutputFolder(const std::string& path)
{
  struct stat s;
  return IsFolder(path) &&
    ((::stat((path + "/" + OutputFolderMark).c_str(), &s) == 0 && S_ISREG(s.st_mode)) || InCorpusStage(path));
}

void CheckReplaceableFolder(const std::string& path, bool force)
{
  struct stat s;
  if (::lstat(path.c_str(), &s) != 0)
  {
    return;
  }
  if (!S_ISDIR(s.st_mode))
  {
    throw std::runtime_error(path + ": exists and is not a folder; refusing to replace it");
  }
  if (!force && !IsEmptyFolder(path) && !IsOutputFolder(path))
  {
    throw std::runtime_error(path + ": the folder exists and was not written by articulate (no " +
      OutputFolderMark + "); refusing to replace it (--force replaces it)");
  }
}

std::string TemporaryFolderFor(const std::string& target)
{
  return HiddenSibling(target, "part");
}

void ReplaceFolder(const std::string& partial, const std::string& target)
{
  struct stat s;
  std::string old;
  if (::lstat(target.c_str(), &s) == 0)
  {
    old = HiddenSibling(target, "old");
    if (std::rename(target.c_str(), old.c_str()) != 0)
    {
      const int error = errno;
      throw std::runtime_error(target + ": cannot move the old version aside (" + std::strerror(error) + ")");
    }
  }
  if (std::rename(partial.c_str(), target.c_str()) != 0)
  {
    const int error = errno;
    if (!old.empty())
    {
      std::rename(old.c_str(), target.c_str());
    }
    throw std::runtime_error(target + ": cannot move the new version into place (" + std::strerror(error) + ")");
  }
  if (!old.empty())
  {
    RemoveDirectory(old);
  }
}

void RecoverAbandonedOutputs(const std::string& folder)
{
  static const std::regex temporary(R"(\.(.+)\.(part|old)-([0-9]+)-[0-9]+)");
  DIR* dir = ::opendir(folder.c_str());
  if (!dir)
  {
    return;
  }
  std::vector<std::string> names;
  while (const dirent* entry = ::readdir(dir))
  {
    names.emplace_back(entry->d_name);
  }
  ::closedir(dir);
  for (const std::string& name : names)
  {
    std::smatch m;
    if (!std::regex_match(name, m, temporary))
    {
      continue;
    }
    const long pid = std::strtol(m[3].str().c_str(), nullptr, 10);
    // Alive (or not ours to ask about): its run may still need it.
    if (pid <= 0 || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH)
    {
      continue;
    }
    const std::string path = folder + "/" + name;
    const std::string target = folder + "/" + m[1].str();
    struct stat s;
    const bool targetThere = ::lstat(target.c_str(), &s) == 0;
    if (m[2] == "old" && !targetThere)
    {
      // Killed between moving the old version aside and the new one in:
      // the old version is the only one, and goes back under its name.
      std::rename(path.c_str(), target.c_str());
    }
    else if (IsFolder(path) && ::lstat((path + "/" + OutputFolderMark).c_str(), &s) == 0)
    {
      // Only a folder the toolkit marked is removed: whatever else carries
      // such a name (a file, an unmarked folder) is left alone.
      RemoveDirectory(path);
    }
  }
}

TemporaryFolder::TemporaryFolder(const std::string& target, const std::string& writer, bool force)
  : Target(target)
  , Path(TemporaryFolderFor(target))
  , Force(force)
{
  RecoverAbandonedOutputs(ParentFolder(target));
  CheckReplaceableFolder(target, force);
  MakeOutputFolder(this->Path, writer);
}

TemporaryFolder::~TemporaryFolder()
{
  if (!this->Committed)
  {
    RemoveDirectory(this->Path);
  }
}

void TemporaryFolder::Commit()
{
  // Again: a user's folder may have appeared under the name meanwhile.
  CheckReplaceableFolder(this->Target, this->Force);
  ReplaceFolder(this->Path, this->Target);
  this->Committed = true;
}

void CheckOutputAgainstInputs(const std::string& output, const std::vector<std::string>& inputs)
{
  if (HasExtension(output, ".pvd"))
  {
    CheckOutputAgainstInputs(output.substr(0, output.size() - 4), inputs);
  }
  const std::string out = ResolvedPath(output);
  for (const std::string& input : inputs)
  {
    if (input.empty())
    {
      continue;
    }
    const std::string in = ResolvedPath(input);
    if (in == out)
    {
      throw std::runtime_error(output + ": is the input " + input + "; refusing to overwrite it");
    }
    if (in.size() > out.size() && in.compare(0, out.size(), out) == 0 && (out == "/" || in[out.size()] == '/'))
    {
      throw std::runtime_error(output + ": the output would replace a folder holding the input " + input);
    }
  }
}

void WriteFileAtomically(const std::string& fileName, const std::string& bytes)
{
  AtomicFile file(fileName);
  {
    std::ofstream out(file.GetTemporaryPath(), std::ios::binary);
    if (!out)
    {
      const int error = errno;
      throw std::runtime_error(fileName + ": cannot write (" + std::strerror(error) + ")");
    }
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out)
    {
      throw std::runtime_error(fileName + ": write failed (disk full?)");
    }
  }
  file.Commit();
}
std::string OutputNamesIn(const std::string& message)
{
  // ".NAME.part-PID-N" -> "NAME": a dot at a path part's start, the name, then the tag.
  static const std::regex temporary(R"((^|[/\s'"(])\.([^/\s]+?)\.part-[0-9]+-[0-9]+)");
  return std::regex_replace(message, temporary, "$1$2");
}
} // namespace articulate
