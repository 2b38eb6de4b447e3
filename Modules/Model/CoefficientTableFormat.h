/**
 * @file CoefficientTableFormat.h
 * @brief The columns of `coefficients.tsv` and their names in the vtkTable, shared by its reader and writer.
 */
#ifndef CoefficientTableFormat_h
#define CoefficientTableFormat_h

#include "ArticulateArrayNames.h"

namespace articulate
{
namespace coefficients
{
/// The fixed columns before a1...aN: (name in the file, name in the table, kind).
enum class Kind
{
  Text,
  Integer,
  Real
};
struct Column
{
  const char* File;
  const char* Table;
  Kind Type;
};
constexpr Column FixedColumns[] = {
  { "sequence", names::Sequence, Kind::Text },
  { "frame", names::Frame, Kind::Integer },
  { "time", names::Time, Kind::Real },
  { "phoneme", names::Phoneme, Kind::Text },
  { "is_viseme", names::IsViseme, Kind::Integer },
  { "kept", "Kept", Kind::Integer },
  { "residual_mm", "Residual", Kind::Real },
};
} // namespace coefficients
} // namespace articulate

#endif
