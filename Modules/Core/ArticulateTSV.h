/**
 * @file ArticulateTSV.h
 * @brief Tab-separated tables with a header row and `#` comment lines.
 *
 * The format of the project's own data files in `Data/`. Not wrapped: a plain
 * C++ helper of Core.
 */
#ifndef ArticulateTSV_h
#define ArticulateTSV_h

#include "ArticulateCoreModule.h" // For export macro

#include <stdexcept> // For std::runtime_error
#include <string>    // For std::string
#include <vector>    // For std::vector

namespace articulate
{
struct ARTICULATECORE_EXPORT TSVTable
{
  std::vector<std::string> Header;
  std::vector<std::vector<std::string>> Rows;
  /// 1-based line number of each row in the source text.
  std::vector<int> Lines;

  /// Index of a column, -1 when absent.
  int Column(const std::string& name) const;
  /// The cell of row r in the named column; throws std::out_of_range when the
  /// column is absent.
  const std::string& Get(std::size_t r, const std::string& column) const;
};

/**
 * Parses a tab-separated table. Lines starting with `#` and blank lines are
 * skipped; the first other line is the header; every row must have as many
 * cells as the header (a trailing empty cell may be left out). Throws
 * std::runtime_error "SOURCE:LINE: reason" otherwise.
 */
ARTICULATECORE_EXPORT TSVTable ParseTSV(const std::string& text, const std::string& source);
} // namespace articulate

#endif
