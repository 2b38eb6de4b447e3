/**
 * @file ArticulateProvenance.h
 * @brief What a stage's output was made from, so that a later stage can refuse stale or mixed inputs.
 *
 * A stage that writes a sequence's output (`preprocessed/<id>/`,
 * `registered/<id>/`) records beside it, in `provenance.json`, the stage,
 * the settings that shape the output, and every input file as it was: its
 * path relative to the corpus, size, modification time and a 64-bit FNV-1a
 * hash of its bytes. A later stage checks the record before it reads the
 * output: an input that changed since (a sequence decoded or simulated again)
 * makes the output stale, and the check says which and what to run. Size and
 * time are compared first; where they differ the hash decides, so a corpus
 * copied without its times is not taken for a changed one. Outputs of earlier
 * versions have no record and are read as before. Not wrapped: a plain C++
 * helper of Core.
 */
#ifndef ArticulateProvenance_h
#define ArticulateProvenance_h

#include "ArticulateCoreModule.h" // For export macro
#include "ArticulateJSON.h"    // For json::Value

#include <cstdint> // For std::uint64_t
#include <string>  // For std::string
#include <vector>  // For std::vector

namespace articulate
{
/// One input file as it was when an output was made from it.
struct ARTICULATECORE_EXPORT ProvenanceInput
{
  std::string File; ///< relative to the corpus folder
  std::uint64_t Size = 0;
  long long Modified = 0; ///< nanoseconds since the epoch
  std::uint64_t Hash = 0; ///< FNV-1a 64 of the bytes
};

struct ARTICULATECORE_EXPORT Provenance
{
  std::string Stage; ///< the command that made the output ("preprocess", "register")
  std::vector<ProvenanceInput> Inputs;
  json::Value Settings = json::Value::object(); ///< the options that shape the output
};

/// The file name of the record inside an output folder.
ARTICULATECORE_EXPORT extern const char* const ProvenanceFileName;

/// The record of `file` (relative to `corpus`) as it is now; std::runtime_error when it cannot be read.
ARTICULATECORE_EXPORT ProvenanceInput RecordInput(const std::string& corpus, const std::string& file);

/// The records of a `.pvd` collection (relative to `corpus`) and of every dataset it lists.
ARTICULATECORE_EXPORT std::vector<ProvenanceInput> RecordCollection(
  const std::string& corpus, const std::string& collection);

/// Writes `folder`/provenance.json (or `folder`/`fileName`: outputs that
/// share a folder with others, as label's beside the recording) atomically.
ARTICULATECORE_EXPORT void WriteProvenance(
  const std::string& folder, const Provenance& provenance, const std::string& fileName = ProvenanceFileName);

/// Reads `folder`/provenance.json (or `fileName`) into `provenance`; false
/// when there is none (an output of an earlier version); std::runtime_error
/// when it is damaged.
ARTICULATECORE_EXPORT bool ReadProvenance(
  const std::string& folder, Provenance& provenance, const std::string& fileName = ProvenanceFileName);

/**
 * Throws std::runtime_error "OUTPUT: made by articulate STAGE from INPUT,
 * which has changed since (...): run articulate STAGE CORPUS again" when an
 * input of the record is missing or differs from what it was. `output` names
 * the output in the message.
 */
ARTICULATECORE_EXPORT void CheckInputsUnchanged(
  const std::string& corpus, const Provenance& provenance, const std::string& output);
} // namespace articulate

#endif
