#include "ArticulateCorpusLock.h"

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <map>
#include <mutex>
#include <stdexcept>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace articulate
{
namespace
{
// The locks this process holds: file -> descriptor, holders and the holding
// process (a child made by fork() inherits the table, not the right to it).
struct Holding
{
  int Descriptor = -1;
  int Holders = 0;
  pid_t Process = 0;
};
std::mutex HeldLock;
std::map<std::string, Holding>& Held()
{
  static std::map<std::string, Holding> held;
  return held;
}

std::string Resolved(const std::string& path)
{
  char buffer[PATH_MAX];
  return ::realpath(path.c_str(), buffer) ? std::string(buffer) : path;
}
} // namespace

std::string CorpusLock::FileOf(const std::string& corpus)
{
  return corpus + "/.articulate-lock";
}

CorpusLock::CorpusLock(const std::string& corpus, const std::string& stage)
  : Key(Resolved(corpus))
{
  std::lock_guard<std::mutex> guard(HeldLock);
  auto found = Held().find(this->Key);
  if (found != Held().end() && found->second.Process == ::getpid())
  {
    ++found->second.Holders; // this process holds it already
    return;
  }
  if (found != Held().end())
  {
    Held().erase(found); // a parent's, before a fork
  }
  const std::string file = FileOf(corpus);
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0)
  {
    const int error = errno;
    throw std::runtime_error(file + ": cannot make the corpus's lock file (" + std::strerror(error) + ")");
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0)
  {
    const int error = errno;
    char holder[256] = { 0 };
    const ssize_t n = ::pread(fd, holder, sizeof(holder) - 1, 0);
    ::close(fd);
    std::string who = n > 0 ? std::string(holder, static_cast<std::size_t>(n)) : std::string("another articulate run");
    while (!who.empty() && (who.back() == '\n' || who.back() == '\0'))
    {
      who.pop_back();
    }
    if (error == EWOULDBLOCK)
    {
      throw std::runtime_error(corpus + ": " + who + " is writing into it; wait for it to end (two runs would mix their files)");
    }
    throw std::runtime_error(file + ": cannot lock the corpus (" + std::strerror(error) + ")");
  }
  // Who holds it, for the message a second run gives.
  char when[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(when, sizeof(when), "%Y-%m-%d %H:%M:%S", std::localtime(&now));
  const std::string text =
    "another articulate " + stage + " (process " + std::to_string(::getpid()) + ", since " + when + ")\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size()))
  {
    // The lock holds without its note; the message of a second run is only vaguer.
  }
  Held()[this->Key] = Holding{ fd, 1, ::getpid() };
}

CorpusLock::~CorpusLock()
{
  std::lock_guard<std::mutex> guard(HeldLock);
  auto found = Held().find(this->Key);
  if (found == Held().end() || found->second.Process != ::getpid() || --found->second.Holders > 0)
  {
    return;
  }
  ::flock(found->second.Descriptor, LOCK_UN);
  ::close(found->second.Descriptor);
  Held().erase(found);
}
std::unique_ptr<CorpusLock> LockOnFirstRank(
  const std::string& corpus, const std::string& stage, int rank, const std::function<void(int&)>& broadcast)
{
  std::unique_ptr<CorpusLock> lock;
  int locked = 1;
  std::string refusal;
  if (rank == 0)
  {
    try
    {
      lock.reset(new CorpusLock(corpus, stage));
    }
    catch (const std::exception& e)
    {
      locked = 0;
      refusal = e.what();
    }
  }
  if (broadcast)
  {
    broadcast(locked);
  }
  if (!locked)
  {
    throw std::runtime_error(rank == 0 ? refusal : "rank 0 could not lock the corpus (its message is above)");
  }
  return lock;
}
} // namespace articulate
