#include "RegistrationSummary.h"

#include "ArticulateJSON.h"

namespace articulate
{
const RegisteredSequenceSummary* RegistrationSummary::Find(const std::string& id) const
{
  for (const auto& s : this->Sequences)
  {
    if (s.Id == id)
    {
      return &s;
    }
  }
  return nullptr;
}

RegistrationSummary ReadRegistrationSummary(const std::string& fileName)
{
  const json::Value value = json::ReadFile(fileName);
  const json::Object root(value, fileName, "");
  RegistrationSummary summary;
  const json::Object reference = root.Child("reference");
  summary.ReferenceSequence = reference.String("sequence");
  summary.ReferenceFrame = static_cast<int>(reference.Integer("frame", 0));
  const std::vector<double> map = root.Numbers("map", 2);
  summary.MapSize[0] = static_cast<int>(map[0]);
  summary.MapSize[1] = static_cast<int>(map[1]);
  summary.Mode = root.String("mode", "multistage");
  summary.CommonMaskVertices = static_cast<long>(root.Integer("common_mask_vertices", 0, 0));
  for (const json::Object& s : root.Children("sequences"))
  {
    RegisteredSequenceSummary sequence;
    sequence.Id = s.String("id");
    sequence.Frames = static_cast<int>(s.Integer("frames", 0));
    sequence.MeanValidFraction = s.Number("mean_valid_fraction", 0.0);
    sequence.MeanAlignmentResidual = s.Number("mean_alignment_residual_mm", 0.0);
    if (s.Has("flagged"))
    {
      for (const json::Object& f : s.Children("flagged"))
      {
        sequence.Flagged[static_cast<int>(f.Integer("frame", 0))] = f.String("reason", "");
      }
    }
    // What the closed-eye decision measured (absent in summaries before 2026-12-17).
    if (s.Has("eye_coverage"))
    {
      const json::Value& coverage = s.Get().at("eye_coverage");
      if (!coverage.is_array())
      {
        throw std::runtime_error(fileName + ": eye_coverage of " + sequence.Id + " is not an array");
      }
      for (std::size_t f = 0; f < coverage.size(); ++f)
      {
        sequence.EyeCoverage[static_cast<int>(f)] = coverage[f].is_number() ? coverage[f].get<double>() : -1.0;
      }
      sequence.ClosedEyeShare = s.Number("closed_eye_threshold", 0.0);
    }
    summary.Sequences.push_back(sequence);
  }
  return summary;
}
void WriteRegistrationSummary(const RegistrationSummary& summary, const std::string& fileName)
{
  json::Value root = json::Value::object();
  root["reference"] = { { "sequence", summary.ReferenceSequence }, { "frame", summary.ReferenceFrame } };
  root["map"] = { summary.MapSize[0], summary.MapSize[1] };
  root["mode"] = summary.Mode;
  root["common_mask_vertices"] = summary.CommonMaskVertices;
  json::Value sequences = json::Value::array();
  for (const RegisteredSequenceSummary& s : summary.Sequences)
  {
    json::Value flagged = json::Value::array();
    for (const auto& f : s.Flagged)
    {
      flagged.push_back({ { "frame", f.first }, { "reason", f.second } });
    }
    json::Value coverage = json::Value::array();
    for (int f = 0; f < s.Frames; ++f)
    {
      const auto it = s.EyeCoverage.find(f);
      coverage.push_back(it == s.EyeCoverage.end() || it->second < 0.0 ? json::Value() : json::Value(it->second));
    }
    sequences.push_back({ { "id", s.Id }, { "frames", s.Frames }, { "mean_valid_fraction", s.MeanValidFraction },
      { "mean_alignment_residual_mm", s.MeanAlignmentResidual }, { "flagged", flagged },
      { "closed_eye_threshold", s.ClosedEyeShare }, { "eye_coverage", coverage } });
  }
  root["sequences"] = sequences;
  json::WriteFile(fileName, root);
}
} // namespace articulate
