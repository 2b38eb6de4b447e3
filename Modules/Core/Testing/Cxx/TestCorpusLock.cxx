// CorpusLock: one process at a time writes into a corpus. A second process
// is refused at once, with the first's stage and process in the message;
// the holder may take it again (nested stages); once it is released, or
// once the holder dies without releasing it, another process gets it; over
// ranks, rank 0 holds it and the others fail with it.
#include "ArticulateAtomicFile.h"
#include "ArticulateCorpusLock.h"
#include "ArticulateTestCheck.h"

#include <cstdlib>
#include <stdexcept>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace
{
// In a child process: 0 when it got the lock, 1 when refused with a message holding `expected`, 2 otherwise.
int TryInChild(const std::string& corpus, const std::string& expected)
{
  const pid_t child = ::fork();
  if (child == 0)
  {
    int code = 2;
    try
    {
      articulate::CorpusLock lock(corpus, "test");
      code = 0;
    }
    catch (const std::runtime_error& e)
    {
      code = std::string(e.what()).find(expected) != std::string::npos ? 1 : 2;
    }
    ::_exit(code);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 3;
}
} // namespace

int TestCorpusLock(int, char*[])
{
  using namespace articulate;
  int failures = 0;
  const std::string corpus = articulate_test::Output("lock-corpus");
  RemoveDirectory(corpus);
  MakeDirectories(corpus);
  {
    CorpusLock lock(corpus, "register");
    const std::string pid = std::to_string(::getpid());
    ARTICULATE_CHECK(failures, TryInChild(corpus, "another articulate register (process " + pid) == 1,
      "a second process was not refused with the first's stage and process");
    {
      CorpusLock again(corpus, "model"); // the same process, a nested stage
    }
    ARTICULATE_CHECK(failures, TryInChild(corpus, "register") == 1, "the lock went with the nested holder");
  }
  ARTICULATE_CHECK(failures, TryInChild(corpus, "") == 0, "released, yet another process could not take it");

  // A holder that dies without releasing: the system drops its lock.
  const pid_t holder = ::fork();
  if (holder == 0)
  {
    new CorpusLock(corpus, "decode"); // never destroyed
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(holder, &status, 0);
  ARTICULATE_CHECK(failures, TryInChild(corpus, "") == 0, "a dead holder's lock stayed");

  // Over ranks: rank 0 holds it; the others hold nothing and fail with rank 0.
  {
    const auto first = LockOnFirstRank(corpus, "model", 0, nullptr);
    ARTICULATE_CHECK(failures, first && TryInChild(corpus, "model") == 1, "rank 0 did not hold the lock");
  }
  {
    const auto other = LockOnFirstRank(corpus, "model", 1, [](int&) {});
    ARTICULATE_CHECK(failures, !other && TryInChild(corpus, "") == 0, "rank 1 took a lock");
  }
  std::string told;
  try
  {
    LockOnFirstRank(corpus, "model", 1, [](int& locked) { locked = 0; });
  }
  catch (const std::runtime_error& e)
  {
    told = e.what();
  }
  ARTICULATE_CHECK(failures, told.find("rank 0 could not lock") != std::string::npos, "rank 1 went on: " << told);

  bool refused = false;
  try
  {
    CorpusLock nowhere(articulate_test::Output("no-such-corpus/deeper"), "register");
  }
  catch (const std::runtime_error& e)
  {
    refused = std::string(e.what()).find("lock file") != std::string::npos;
  }
  ARTICULATE_CHECK(failures, refused, "a corpus folder that does not exist was locked");
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
