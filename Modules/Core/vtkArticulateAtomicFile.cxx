#include "vtkArticulateAtomicFile.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

namespace articulate
{
namespace
{
std::atomic<unsigned> TemporaryCounter{ 0 };
}

AtomicFile::AtomicFile(const std::string& target)
  : Target(target)
{
  const std::size_t slash = target.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "" : target.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? target : target.substr(slash + 1);
  this->Temporary = folder + "." + name + ".part-" + std::to_string(::getpid()) + "-" +
    std::to_string(TemporaryCounter++);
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
} // namespace articulate
