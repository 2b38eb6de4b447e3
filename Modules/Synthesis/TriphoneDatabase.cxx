#include "TriphoneDatabase.h"

#include <stdexcept>

namespace articulate
{
namespace synthesis
{
namespace
{
struct Span
{
  std::size_t First = 0; ///< row of the viseme
  std::string Phoneme;
};
} // namespace

std::vector<Triphone> BuildTriphones(const std::vector<FrameRow>& rows)
{
  std::vector<Triphone> triphones;
  const Eigen::Index K = rows.empty() ? 0 : rows.front().Coefficients.size();
  std::size_t begin = 0;
  while (begin < rows.size())
  {
    // One sequence's rows, cut where a frame is missing.
    std::size_t end = begin + 1;
    while (end < rows.size() && rows[end].Sequence == rows[begin].Sequence && rows[end].Frame == rows[end - 1].Frame + 1)
    {
      ++end;
    }
    std::vector<Span> spans;
    for (std::size_t r = begin; r < end; ++r)
    {
      if (rows[r].Coefficients.size() != K)
      {
        throw std::invalid_argument("frame " + std::to_string(rows[r].Frame) + " of " + rows[r].Sequence +
          " has another number of coefficients than the first frame");
      }
      // A span starts at a viseme; a run that starts inside a span (after a
      // missing frame) has no viseme there.
      if (!rows[r].Phoneme.empty() && (rows[r].IsViseme || (r > begin && rows[r].Phoneme != rows[r - 1].Phoneme)))
      {
        spans.push_back({ r, rows[r].Phoneme });
      }
    }
    for (std::size_t s = 0; s + 2 < spans.size(); ++s)
    {
      Triphone t;
      t.Sequence = rows[begin].Sequence;
      const std::size_t first = spans[s].First, central = spans[s + 1].First, last = spans[s + 2].First;
      t.Phonemes = { spans[s].Phoneme, spans[s + 1].Phoneme, spans[s + 2].Phoneme };
      t.Frames = { rows[first].Frame, rows[central].Frame, rows[last].Frame };
      t.Times = { rows[first].Time, rows[central].Time, rows[last].Time };
      t.Curve.resize(static_cast<Eigen::Index>(last - first + 1), K);
      for (std::size_t r = first; r <= last; ++r)
      {
        t.Curve.row(static_cast<Eigen::Index>(r - first)) = rows[r].Coefficients.transpose();
      }
      triphones.push_back(std::move(t));
    }
    begin = end;
  }
  return triphones;
}
} // namespace synthesis
} // namespace articulate
