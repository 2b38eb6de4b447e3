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
    sequences.push_back({ { "id", s.Id }, { "frames", s.Frames }, { "mean_valid_fraction", s.MeanValidFraction },
      { "mean_alignment_residual_mm", s.MeanAlignmentResidual }, { "flagged", flagged } });
  }
  root["sequences"] = sequences;
  json::WriteFile(fileName, root);
}
} // namespace articulate
