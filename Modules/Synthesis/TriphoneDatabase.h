/**
 * @file TriphoneDatabase.h
 * @brief The triphone database of thesis chapter 11 as a plain Eigen kernel.
 *
 * A recorded sequence is a run of phoneme spans; the first frame of a span is
 * its viseme (thesis 8.4.2). A triphone |v1, v2, v3| is the coefficient
 * trajectory from the previous span's viseme v1 through the central viseme
 * v2 to the next span's viseme v3: the central viseme's shape in its context
 * and both transitions around it (chapter 11). Every three consecutive spans
 * of a sequence give one, as long as the frames from v1 to v3 are all there
 * (a frame the registration flagged breaks the run). Beyond a sequence's ends
 * is silence: its first span gets the triphone |SIL, first, second| with v1
 * = v2, its last span |second to last, last, SIL| with v3 its last frame.
 */
#ifndef TriphoneDatabase_h
#define TriphoneDatabase_h

#include "ArticulateSynthesisModule.h" // For export macro

#include <Eigen/Dense> // For the trajectories

#include <array>  // For std::array
#include <map>    // For std::map
#include <string> // For std::string
#include <vector> // For std::vector

class vtkTable;

namespace articulate
{
namespace synthesis
{
/// One frame of the coefficient table.
struct ARTICULATESYNTHESIS_EXPORT FrameRow
{
  std::string Sequence;
  int Frame = 0;
  double Time = 0.0;
  std::string Phoneme;
  bool IsViseme = false;
  Eigen::VectorXd Coefficients;
};

struct ARTICULATESYNTHESIS_EXPORT Triphone
{
  std::string Sequence;
  /// Previous, central and next phoneme.
  std::array<std::string, 3> Phonemes;
  /// The frames of v1, v2 and v3 in the sequence.
  std::array<int, 3> Frames{};
  /// Their times (s).
  std::array<double, 3> Times{};
  /// The coefficients of frames v1..v3 (one row a frame).
  Eigen::MatrixXd Curve;

  /// The row of v2 in Curve.
  Eigen::Index CentralRow() const { return this->Frames[1] - this->Frames[0]; }
};

/// The rows of a coefficient table (Sequence, Frame, Time, Phoneme,
/// IsViseme, a1...); std::runtime_error naming a missing column.
ARTICULATESYNTHESIS_EXPORT std::vector<FrameRow> FrameRowsOf(vtkTable* coefficients);

/// Each phoneme's viseme code from a viseme table (Phoneme, Code).
ARTICULATESYNTHESIS_EXPORT std::map<std::string, std::vector<int>> CodesOf(vtkTable* visemes);

/// The triphones of the frames (in table order: each sequence's frames in
/// order). Throws std::invalid_argument on rows whose coefficients differ in
/// length.
ARTICULATESYNTHESIS_EXPORT std::vector<Triphone> BuildTriphones(const std::vector<FrameRow>& rows);

/**
 * The database as a table (the file `articulate triphones` stores beside the
 * model, `model/triphone-database.tsv`): one row a triphone, `Sequence`,
 * `Previous`, `Central`, `Next` (phonemes), `PreviousFrame`,
 * `CentralFrame`, `NextFrame`, `PreviousTime`, `CentralTime`, `NextTime`
 * (frames and seconds of v1, v2, v3 in their sequence), and, where `codes`
 * is not empty, the visemes' codes `PreviousCode`, `CentralCode`,
 * `NextCode` (text; PIT's zeros for a phoneme without one): the index a
 * substitution searches. The curves stay in the coefficient table.
 */
ARTICULATESYNTHESIS_EXPORT void TriphonesToTable(const std::vector<Triphone>& triphones,
  const std::map<std::string, std::vector<int>>& codes, vtkTable* table);

/**
 * A stored database's triphones, their curves taken from `rows` (the model's
 * coefficient table). std::runtime_error naming the first triphone that does
 * not belong to the rows: its frames missing or not consecutive, its central
 * frame not a viseme of its phoneme, or its times not theirs (a database of
 * another model, or of this one before it was made again).
 */
ARTICULATESYNTHESIS_EXPORT std::vector<Triphone> TriphonesFromTable(vtkTable* table, const std::vector<FrameRow>& rows);

/// Each phoneme's average viseme: the mean coefficients of its viseme frames
/// (the first frame of each span, thesis 8.4.2), the clusters of thesis 8.6.
ARTICULATESYNTHESIS_EXPORT std::map<std::string, Eigen::VectorXd> AverageVisemes(const std::vector<FrameRow>& rows);
/// The neutral face (PIT, "the neutral head", thesis Table 10.1; 12.2's
/// long pauses): the mean coefficients of every silent frame (`silence`
/// spans, all their frames: the mouth at rest between sentences), rather than
/// of their first frames only, which catch the mouth still closing after the
/// last word. Empty when no frame is silent.
ARTICULATESYNTHESIS_EXPORT Eigen::VectorXd NeutralFace(const std::vector<FrameRow>& rows, const std::string& silence);
} // namespace synthesis
} // namespace articulate

#endif
