/**
 * @file vtkArticulateAtomicFile.h
 * @brief Outputs that appear whole or not at all.
 *
 * Every writer of the toolkit writes to a temporary name beside the target and
 * renames it when complete (rename is atomic within a file system), so a
 * failed or interrupted run never leaves a half-written output behind. Not
 * wrapped: a plain C++ helper of Core.
 */
#ifndef vtkArticulateAtomicFile_h
#define vtkArticulateAtomicFile_h

#include "ArticulateCoreModule.h" // For export macro

#include <string> // For std::string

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

/// Removes a folder and everything in it (no error when it does not exist).
ARTICULATECORE_EXPORT void RemoveDirectory(const std::string& path);

/// Writes bytes to a file atomically; throws std::runtime_error
/// "FILE: reason" on failure, leaving no file behind.
ARTICULATECORE_EXPORT void WriteFileAtomically(const std::string& fileName, const std::string& bytes);
} // namespace articulate

#endif
