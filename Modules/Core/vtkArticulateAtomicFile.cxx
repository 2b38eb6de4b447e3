#include "vtkArticulateAtomicFile.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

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
