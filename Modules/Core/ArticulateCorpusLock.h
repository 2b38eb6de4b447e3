/**
 * @file ArticulateCorpusLock.h
 * @brief A stage's hold on a corpus, so that two runs never write into one corpus at once.
 *
 * Two `articulate register` runs started on a corpus half a second apart
 * used to mix their frames in one output folder. A stage that writes into a
 * corpus holds a CorpusLock for as long as it writes: an exclusive flock(2)
 * on `CORPUS/.articulate-lock`, which the system releases when the holder
 * ends, however it ends (a killed run leaves no stale lock). A second holder
 * in another process is refused at once with the stage, process and start
 * of the first; the same process may hold it again (the demo runs every
 * stage in one process, and a stage may run another). Not wrapped: a plain
 * C++ helper of Core that the corpus classes use.
 */
#ifndef ArticulateCorpusLock_h
#define ArticulateCorpusLock_h

#include "ArticulateCoreModule.h" // For export macro

#include <functional> // For std::function
#include <memory>     // For std::unique_ptr
#include <string>     // For std::string

namespace articulate
{
class ARTICULATECORE_EXPORT CorpusLock
{
public:
  /// Takes the lock; std::runtime_error "CORPUS: another articulate STAGE
  /// (process P, since TIME) is writing into it; ..." when another process
  /// holds it, or when the lock file cannot be made.
  CorpusLock(const std::string& corpus, const std::string& stage);
  ~CorpusLock();
  CorpusLock(const CorpusLock&) = delete;
  CorpusLock& operator=(const CorpusLock&) = delete;

  /// The lock file of a corpus.
  static std::string FileOf(const std::string& corpus);

private:
  std::string Key;
};

/**
 * The lock for a run over processes (MPI ranks): rank 0 takes it, and
 * `broadcast` (the controller's Broadcast of one int from rank 0; nullptr
 * for one process) tells the others whether it did, so that all fail
 * together. Returns rank 0's lock (nullptr on the others); throws
 * std::runtime_error on every rank when rank 0 could not take it.
 */
ARTICULATECORE_EXPORT std::unique_ptr<CorpusLock> LockOnFirstRank(
  const std::string& corpus, const std::string& stage, int rank, const std::function<void(int&)>& broadcast);
} // namespace articulate

#endif
