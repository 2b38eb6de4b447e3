/**
 * @file ArticulateAtomicFile.h
 * @brief Outputs that appear whole or not at all.
 *
 * Every writer of the toolkit writes to a temporary name beside the target and
 * renames it when complete (rename is atomic within a file system), so a
 * failed or interrupted run never leaves a half-written output behind. Not
 * wrapped: a plain C++ helper of Core.
 */
#ifndef ArticulateAtomicFile_h
#define ArticulateAtomicFile_h

#include "ArticulateCoreModule.h" // For export macro

#include <string> // For std::string
#include <vector> // For std::vector

namespace articulate
{
/**
 * A temporary path for `target` (same folder, hidden, unique to this process).
 * Commit() renames it to the target; the destructor removes it when Commit()
 * was not called (an error path).
 */
class ARTICULATECORE_EXPORT AtomicFile
{
public:
  explicit AtomicFile(const std::string& target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& GetTemporaryPath() const { return this->Temporary; }
  const std::string& GetTarget() const { return this->Target; }
  /// Renames the temporary file to the target; throws std::runtime_error when
  /// the temporary file is missing or the rename fails.
  void Commit();

private:
  std::string Target;
  std::string Temporary;
  bool Committed = false;
};

/// Creates a folder and its parents; std::runtime_error "PATH: reason" when it cannot.
ARTICULATECORE_EXPORT void MakeDirectories(const std::string& path);

/// The folder a path is in ("a/b/" and "a/b" -> "a"; "b" -> "."; "/b" -> "/").
ARTICULATECORE_EXPORT std::string ParentFolder(const std::string& path);
/// A path's last part ("a/b/" -> "b").
ARTICULATECORE_EXPORT std::string LastPathPart(const std::string& path);
/// Whether a path ends in `extension` (".pvd"), case as given, and has a name before it.
ARTICULATECORE_EXPORT bool HasExtension(const std::string& path, const std::string& extension);

/// Removes a folder and everything in it (no error when it does not exist).
ARTICULATECORE_EXPORT void RemoveDirectory(const std::string& path);

/**
 * The file that marks a folder as written by the toolkit. A folder output that
 * exists and holds no mark is a user's folder: it is never removed or replaced
 * unless the user forces it (`--force`).
 */
ARTICULATECORE_EXPORT extern const char* const OutputFolderMark;

/// Creates `path` (and its parents) and marks it as the toolkit's (`writer`
/// names the class or command that writes it).
ARTICULATECORE_EXPORT void MakeOutputFolder(const std::string& path, const std::string& writer);

/// True when `path` is a folder that holds the toolkit's mark, or lies inside
/// a corpus's stage folders (`sequences/`, `truth/`, `preprocessed/`,
/// `registered/`, `model/` beside our corpus.json: corpora of earlier
/// versions had no marks).
ARTICULATECORE_EXPORT bool IsOutputFolder(const std::string& path);

/**
 * Throws std::runtime_error unless `path` may be replaced by a folder output:
 * it does not exist, is an empty folder, or is a folder the toolkit wrote (or
 * `force` is set and it is a folder). Call before any work, so that a refusal
 * costs nothing.
 */
ARTICULATECORE_EXPORT void CheckReplaceableFolder(const std::string& path, bool force);

/// A hidden temporary folder name beside `target`, unique to this process and
/// call: removing it on an error path can never remove a user's folder.
ARTICULATECORE_EXPORT std::string TemporaryFolderFor(const std::string& target);

/**
 * Moves the complete folder `partial` to `target`. An old `target` is first
 * moved aside and removed only once the new one is in place, so at every
 * moment one whole version exists under the name. Throws std::runtime_error
 * when a rename fails (the old target is put back).
 */
ARTICULATECORE_EXPORT void ReplaceFolder(const std::string& partial, const std::string& target);

/**
 * What runs that were killed left in `folder`: temporary folder outputs
 * (".NAME.part-PID-N") of processes that no longer exist are removed, and an
 * old version moved aside (".NAME.old-PID-N") is removed where NAME exists,
 * else put back under NAME (the run died between the two renames of
 * ReplaceFolder). Only folders holding the toolkit's mark are ever removed;
 * files and unmarked folders, and another live process's temporaries, are
 * left alone.
 * TemporaryFolder calls it for its target's folder.
 */
ARTICULATECORE_EXPORT void RecoverAbandonedOutputs(const std::string& folder);

/**
 * A folder output under construction: a marked temporary folder beside
 * `target` (TemporaryFolderFor); Commit() moves it into place (ReplaceFolder),
 * the destructor removes it when Commit() was not called (an error path).
 * The constructor and Commit() both check the target with
 * CheckReplaceableFolder(target, force): no folder output can replace a
 * user's folder, whatever its caller checked before.
 */
class ARTICULATECORE_EXPORT TemporaryFolder
{
public:
  TemporaryFolder(const std::string& target, const std::string& writer, bool force = false);
  ~TemporaryFolder();
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;

  const std::string& GetPath() const { return this->Path; }
  const std::string& GetTarget() const { return this->Target; }
  void Commit();

private:
  std::string Target;
  std::string Path;
  bool Force = false;
  bool Committed = false;
};

/**
 * Throws std::runtime_error "OUTPUT: is the input INPUT" or "OUTPUT: the
 * output folder would hold the input INPUT" when an output is one of the
 * inputs or a folder that contains one (paths compared after resolving `.`,
 * `..` and symbolic links). Empty inputs are skipped. A `.pvd` output stands
 * for its frame folder too (the name without `.pvd`, which the toolkit's
 * sequence writers fill), checked first.
 */
ARTICULATECORE_EXPORT void CheckOutputAgainstInputs(
  const std::string& output, const std::vector<std::string>& inputs);

/**
 * A message with every temporary name of an output (".NAME.part-PID-N", as
 * AtomicFile and TemporaryFolder make them) given as the output's own name
 * NAME: what the user asked for, not where it was being assembled.
 */
ARTICULATECORE_EXPORT std::string OutputNamesIn(const std::string& message);

/// Writes bytes to a file atomically; throws std::runtime_error
/// "FILE: reason" on failure, leaving no file behind.
ARTICULATECORE_EXPORT void WriteFileAtomically(const std::string& fileName, const std::string& bytes);
} // namespace articulate

#endif
