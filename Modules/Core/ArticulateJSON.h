/**
 * @file ArticulateJSON.h
 * @brief Reading, checking and writing the toolkit's JSON files (every stage uses it: no JSON by hand).
 *
 * Errors name the file, and the line for syntax errors or the key path for a
 * value of the wrong type ("corpus.json: sequences[2].frames must be ...").
 */
#ifndef ArticulateJSON_h
#define ArticulateJSON_h

#include "ArticulateCoreModule.h" // For export macro

#include <nlohmann/json.hpp> // For nlohmann::json

#include <stdexcept>
#include <string>
#include <vector>

namespace articulate
{
namespace json
{
using Value = nlohmann::json;

/// The deepest nesting of arrays and objects ReadFile accepts.
constexpr int MaximumDepth = 256;

/// The largest image or projector side (pixels) the toolkit's files may give:
/// far beyond any camera, small enough that no pixel count overflows.
constexpr int MaximumImageSide = 65536;

/// Parses a JSON file; std::runtime_error "FILE:LINE: reason" on failure.
ARTICULATECORE_EXPORT Value ReadFile(const std::string& fileName);

/// Writes a JSON value (indented) atomically.
ARTICULATECORE_EXPORT void WriteFile(const std::string& fileName, const Value& value);

/// A checked view of one JSON object inside a file.
class ARTICULATECORE_EXPORT Object
{
public:
  Object(const Value& value, std::string source, std::string path);

  bool Has(const std::string& key) const;
  double Number(const std::string& key) const;
  double Number(const std::string& key, double fallback) const;
  long long Integer(const std::string& key, long long minimum) const;
  long long Integer(const std::string& key, long long minimum, long long fallback) const;
  /// An integer from minimum to maximum that fits an int (sizes, frame counts).
  int Bounded(const std::string& key, int minimum, int maximum) const;
  std::string String(const std::string& key) const;
  std::string String(const std::string& key, const std::string& fallback) const;
  bool Boolean(const std::string& key, bool fallback) const;
  std::vector<double> Numbers(const std::string& key, std::size_t count) const;
  Object Child(const std::string& key) const;
  /// The array under key, each element an object.
  std::vector<Object> Children(const std::string& key) const;
  /// Members not in `known`, to carry through a read/write round trip.
  Value Others(const std::vector<std::string>& known) const;
  /// A file's header: "format" must be `format` and "version" (default 1)
  /// at most `newestVersion`, which this reader knows; the version read.
  int FormatVersion(const std::string& format, int newestVersion) const;

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const;
  const Value& Get() const { return *this->Data; }

private:
  const Value& Member(const std::string& key) const;
  const Value* Data;
  std::string Source;
  std::string Path;
};
} // namespace json
} // namespace articulate

#endif
