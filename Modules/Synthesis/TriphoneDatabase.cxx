#include "TriphoneDatabase.h"

#include "AnalysisTables.h"
#include "ArticulateArrayNames.h"
#include "VisemeSubstitution.h"
#include "vtkAbstractArray.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include <cmath>
#include <stdexcept>

namespace articulate
{
namespace synthesis
{
std::vector<FrameRow> FrameRowsOf(vtkTable* coefficients)
{
  const Eigen::MatrixXd values = tables::NumberedColumns(coefficients, names::CoefficientPrefix);
  const auto sequences = tables::TextColumn(coefficients, names::Sequence);
  const auto frames = tables::IntegerColumn(coefficients, names::Frame);
  const auto phonemes = tables::TextColumn(coefficients, names::Phoneme);
  const auto isViseme = tables::IntegerColumn(coefficients, names::IsViseme);
  vtkAbstractArray* times = coefficients->GetColumnByName(names::Time);
  if (!times)
  {
    throw std::runtime_error("the coefficient table has no column Time");
  }
  std::vector<FrameRow> rows(static_cast<std::size_t>(values.rows()));
  for (Eigen::Index r = 0; r < values.rows(); ++r)
  {
    FrameRow& row = rows[static_cast<std::size_t>(r)];
    row.Sequence = sequences[static_cast<std::size_t>(r)];
    row.Frame = static_cast<int>(frames[static_cast<std::size_t>(r)]);
    row.Time = times->GetVariantValue(r).ToDouble();
    row.Phoneme = phonemes[static_cast<std::size_t>(r)];
    row.IsViseme = isViseme[static_cast<std::size_t>(r)] != 0;
    row.Coefficients = values.row(r).transpose();
  }
  return rows;
}

std::map<std::string, std::vector<int>> CodesOf(vtkTable* visemes)
{
  std::map<std::string, std::vector<int>> codes;
  const auto phonemes = tables::TextColumn(visemes, names::Phoneme);
  const auto texts = tables::TextColumn(visemes, names::Code);
  for (std::size_t r = 0; r < texts.size(); ++r)
  {
    codes[phonemes[r]] = substitution::ParseCode(texts[r]);
  }
  return codes;
}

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
    // Beyond a sequence's ends is silence (the still start, the tail): its
    // first span has SIL before it (v1 = v2) and its last SIL after it (v3 =
    // the last frame), so that they have triphones too.
    const bool sequenceStart = begin == 0 || rows[begin - 1].Sequence != rows[begin].Sequence;
    const bool sequenceEnd = end == rows.size() || rows[end].Sequence != rows[begin].Sequence;
    auto add = [&](const std::string& previous, std::size_t first, std::size_t central, const std::string& next,
                 std::size_t last) {
      Triphone t;
      t.Sequence = rows[begin].Sequence;
      t.Phonemes = { previous, rows[central].Phoneme, next };
      t.Frames = { rows[first].Frame, rows[central].Frame, rows[last].Frame };
      t.Times = { rows[first].Time, rows[central].Time, rows[last].Time };
      t.Curve.resize(static_cast<Eigen::Index>(last - first + 1), K);
      for (std::size_t r = first; r <= last; ++r)
      {
        t.Curve.row(static_cast<Eigen::Index>(r - first)) = rows[r].Coefficients.transpose();
      }
      triphones.push_back(std::move(t));
    };
    if (sequenceStart && spans.size() >= 2 && spans[0].First == begin)
    {
      add(SilenceName, spans[0].First, spans[0].First, spans[1].Phoneme, spans[1].First);
    }
    for (std::size_t s = 0; s + 2 < spans.size(); ++s)
    {
      add(spans[s].Phoneme, spans[s].First, spans[s + 1].First, spans[s + 2].Phoneme, spans[s + 2].First);
    }
    if (sequenceEnd && spans.size() >= 2)
    {
      add(spans[spans.size() - 2].Phoneme, spans[spans.size() - 2].First, spans.back().First, SilenceName, end - 1);
    }
    begin = end;
  }
  return triphones;
}
std::map<std::string, Eigen::VectorXd> AverageVisemes(const std::vector<FrameRow>& rows)
{
  std::map<std::string, Eigen::VectorXd> sums;
  std::map<std::string, int> counts;
  for (const FrameRow& row : rows)
  {
    if (!row.IsViseme || row.Phoneme.empty())
    {
      continue;
    }
    auto found = sums.find(row.Phoneme);
    if (found == sums.end())
    {
      sums[row.Phoneme] = row.Coefficients;
    }
    else
    {
      found->second += row.Coefficients;
    }
    ++counts[row.Phoneme];
  }
  for (auto& entry : sums)
  {
    entry.second /= static_cast<double>(counts[entry.first]);
  }
  return sums;
}
Eigen::VectorXd NeutralFace(const std::vector<FrameRow>& rows, const std::string& silence)
{
  Eigen::VectorXd sum;
  int count = 0;
  for (const FrameRow& row : rows)
  {
    if (row.Phoneme == silence)
    {
      sum = count == 0 ? row.Coefficients : Eigen::VectorXd(sum + row.Coefficients);
      ++count;
    }
  }
  return count > 0 ? Eigen::VectorXd(sum / count) : Eigen::VectorXd();
}
namespace
{
// The database table's columns, v1, v2 and v3 in turn.
constexpr const char* Roles[3] = { "Previous", "Central", "Next" };
// Times that agree (s): the coefficient table's are written to 17 digits.
constexpr double TimeTolerance = 1e-6;
}

void TriphonesToTable(
  const std::vector<Triphone>& triphones, const std::map<std::string, std::vector<int>>& codes, vtkTable* table)
{
  table->Initialize();
  vtkNew<vtkStringArray> sequence;
  sequence->SetName(names::Sequence);
  table->AddColumn(sequence);
  vtkStringArray* phonemes[3];
  vtkIntArray* frames[3];
  vtkDoubleArray* times[3];
  vtkStringArray* codeColumns[3] = { nullptr, nullptr, nullptr };
  for (int v = 0; v < 3; ++v)
  {
    vtkNew<vtkStringArray> phoneme;
    phoneme->SetName(Roles[v]);
    table->AddColumn(phoneme);
    phonemes[v] = phoneme;
  }
  for (int v = 0; v < 3; ++v)
  {
    vtkNew<vtkIntArray> frame;
    frame->SetName((std::string(Roles[v]) + "Frame").c_str());
    table->AddColumn(frame);
    frames[v] = frame;
  }
  for (int v = 0; v < 3; ++v)
  {
    vtkNew<vtkDoubleArray> time;
    time->SetName((std::string(Roles[v]) + "Time").c_str());
    table->AddColumn(time);
    times[v] = time;
  }
  const std::vector<int> pit(codes.empty() ? 0 : codes.begin()->second.size(), 0);
  for (int v = 0; v < 3 && !codes.empty(); ++v)
  {
    vtkNew<vtkStringArray> code;
    code->SetName((std::string(Roles[v]) + "Code").c_str());
    table->AddColumn(code);
    codeColumns[v] = code;
  }
  for (const Triphone& t : triphones)
  {
    sequence->InsertNextValue(t.Sequence);
    for (std::size_t v = 0; v < 3; ++v)
    {
      phonemes[v]->InsertNextValue(t.Phonemes[v]);
      frames[v]->InsertNextValue(t.Frames[v]);
      times[v]->InsertNextValue(t.Times[v]);
      if (codeColumns[v])
      {
        const auto found = codes.find(t.Phonemes[v]);
        codeColumns[v]->InsertNextValue(substitution::CodeString(found == codes.end() ? pit : found->second));
      }
    }
  }
}

std::vector<Triphone> TriphonesFromTable(vtkTable* table, const std::vector<FrameRow>& rows)
{
  const auto sequences = tables::TextColumn(table, names::Sequence);
  std::array<std::vector<std::string>, 3> phonemes;
  std::array<std::vector<long long>, 3> frames;
  std::array<vtkAbstractArray*, 3> times{};
  for (std::size_t v = 0; v < 3; ++v)
  {
    phonemes[v] = tables::TextColumn(table, Roles[v]);
    frames[v] = tables::IntegerColumn(table, std::string(Roles[v]) + "Frame");
    times[v] = table->GetColumnByName((std::string(Roles[v]) + "Time").c_str());
    if (!times[v])
    {
      throw std::runtime_error(std::string("the triphone database has no column ") + Roles[v] + "Time");
    }
  }
  // Where each sequence's frames are among the rows.
  std::map<std::pair<std::string, int>, std::size_t> rowOf;
  for (std::size_t r = 0; r < rows.size(); ++r)
  {
    rowOf[{ rows[r].Sequence, rows[r].Frame }] = r;
  }
  const Eigen::Index K = rows.empty() ? 0 : rows.front().Coefficients.size();
  std::vector<Triphone> triphones(sequences.size());
  for (std::size_t i = 0; i < sequences.size(); ++i)
  {
    Triphone& t = triphones[i];
    t.Sequence = sequences[i];
    for (std::size_t v = 0; v < 3; ++v)
    {
      t.Phonemes[v] = phonemes[v][i];
      t.Frames[v] = static_cast<int>(frames[v][i]);
      t.Times[v] = times[v]->GetVariantValue(static_cast<vtkIdType>(i)).ToDouble();
    }
    const std::string which = "triphone " + std::to_string(i + 1) + " (" + t.Phonemes[0] + " " + t.Phonemes[1] + " " +
      t.Phonemes[2] + " of " + t.Sequence + ", frames " + std::to_string(t.Frames[0]) + "-" + std::to_string(t.Frames[2]) + ")";
    if (!(t.Frames[0] <= t.Frames[1] && t.Frames[1] <= t.Frames[2]))
    {
      throw std::runtime_error("the triphone database's " + which + " has its frames out of order");
    }
    t.Curve.resize(t.Frames[2] - t.Frames[0] + 1, K);
    for (int f = t.Frames[0]; f <= t.Frames[2]; ++f)
    {
      const auto found = rowOf.find({ t.Sequence, f });
      if (found == rowOf.end())
      {
        throw std::runtime_error("the triphone database does not belong to this model: its " + which +
          " needs frame " + std::to_string(f) + ", which the coefficient table does not hold");
      }
      const FrameRow& row = rows[found->second];
      const int role = f == t.Frames[1] ? 1 : f == t.Frames[0] ? 0 : f == t.Frames[2] ? 2 : -1;
      if (role >= 0 && std::abs(row.Time - t.Times[static_cast<std::size_t>(role)]) > TimeTolerance)
      {
        throw std::runtime_error("the triphone database does not belong to this model: its " + which + " has frame " +
          std::to_string(f) + " at " + std::to_string(t.Times[static_cast<std::size_t>(role)]) +
          " s, the coefficient table at " + std::to_string(row.Time) + " s");
      }
      if (role == 1 && (row.Phoneme != t.Phonemes[1] || !row.IsViseme))
      {
        throw std::runtime_error("the triphone database does not belong to this model: its " + which +
          " has its central viseme at frame " + std::to_string(f) + ", which the coefficient table labels " +
          (row.Phoneme.empty() ? std::string("with no phoneme") : row.Phoneme) + (row.IsViseme ? "" : ", not a viseme"));
      }
      t.Curve.row(f - t.Frames[0]) = row.Coefficients.transpose();
    }
  }
  return triphones;
}
} // namespace synthesis
} // namespace articulate
