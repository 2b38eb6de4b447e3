#include "vtkTriphoneSynthesizer.h"

#include "AnalysisTables.h"
#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateJSON.h"
#include "ArticulateNameIndex.h"
#include "TriphoneSynthesis.h"
#include "VisemeSubstitution.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <stdexcept>
#include <string>

vtkStandardNewMacro(vtkTriphoneSynthesizer);

vtkTriphoneSynthesizer::vtkTriphoneSynthesizer()
{
  this->SetNumberOfInputPorts(4);
  this->SetNumberOfOutputPorts(2);
}

int vtkTriphoneSynthesizer::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
  if (port >= 2)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkTriphoneSynthesizer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTable* segments = vtkTable::GetData(inputVector[0]);
  vtkTable* coefficients = vtkTable::GetData(inputVector[1]);
  vtkTable* visemes = vtkTable::GetData(inputVector[2]);
  vtkTable* stored = vtkTable::GetData(inputVector[3]);
  vtkTable* trajectory = vtkTable::GetData(outputVector, 0);
  vtkTable* report = vtkTable::GetData(outputVector, 1);
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    using namespace articulate;
    if (!coefficients || (!visemes && this->Method == TRIPHONE))
    {
      throw std::runtime_error("vtkTriphoneSynthesizer: the coefficient table (port 1) and, for the triphone method, the viseme table (port 2) are needed");
    }
    // The database: the stored one (checked against the coefficient table) or
    // built from the coefficient table.
    const std::vector<synthesis::FrameRow> rows = synthesis::FrameRowsOf(coefficients);
    const Eigen::Index K = rows.empty() ? 0 : rows.front().Coefficients.size();
    const std::vector<synthesis::Triphone> database =
      stored ? synthesis::TriphonesFromTable(stored, rows) : synthesis::BuildTriphones(rows);
    if (database.empty())
    {
      throw std::runtime_error("the coefficient table holds no triphone (are its frames labelled? articulate label)");
    }
    // The codes (the triphone method) or the average visemes (the baselines).
    const std::map<std::string, std::vector<int>> codes =
      this->Method == TRIPHONE ? synthesis::CodesOf(visemes) : std::map<std::string, std::vector<int>>();
    const std::map<std::string, Eigen::VectorXd> averages = synthesis::AverageVisemes(rows);
    // The targets.
    std::vector<synthesis::TargetSegment> targets;
    vtkAbstractArray* start = segments->GetColumnByName(names::Start);
    vtkAbstractArray* end = segments->GetColumnByName(names::End);
    const auto labels = tables::TextColumn(segments, names::Phoneme);
    if (!start || !end)
    {
      throw std::runtime_error("the target segments have no Start or End column");
    }
    for (vtkIdType r = 0; r < segments->GetNumberOfRows(); ++r)
    {
      targets.push_back({ start->GetVariantValue(r).ToDouble(), end->GetVariantValue(r).ToDouble(), labels[static_cast<std::size_t>(r)] });
    }
    synthesis::SynthesisOptions options;
    options.MaximumCandidates = this->MaximumCandidates;
    options.Concatenation = static_cast<synthesis::ConcatenationCost>(this->ConcatenationCost);
    options.Rate = this->Rate;
    options.CutOff = this->CutOff;
    options.LongPause = this->LongPause;
    options.MotionBlur = this->MotionBlur;
    options.NeutralFace = synthesis::NeutralFace(rows, SilenceName); // the corpus's own rest
    const synthesis::SynthesisResult result = this->Method == AVERAGE
      ? synthesis::SynthesizeAverage(averages, targets, K, options)
      : this->Method == PCA
      ? synthesis::Synthesize(database,
          synthesis::DistanceSubstitutionRule(averages, this->NearestClusters, this->MaximumDistance), targets,
          K, options)
      : synthesis::Synthesize(database, codes, targets, K, options);

    trajectory->Initialize();
    vtkNew<vtkDoubleArray> time;
    time->SetName(names::Time);
    for (Eigen::Index s = 0; s < result.Times.size(); ++s)
    {
      time->InsertNextValue(result.Times(s));
    }
    trajectory->AddColumn(time);
    tables::SetNumberedColumns(trajectory, names::CoefficientPrefix, result.Trajectory);

    report->Initialize();
    vtkNew<vtkStringArray> phoneme, sequence, previous, central, next;
    vtkNew<vtkDoubleArray> segmentStart, segmentEnd, concatenation, theta;
    vtkNew<vtkIntArray> centralFrame;
    phoneme->SetName(names::Phoneme);
    segmentStart->SetName(names::Start);
    segmentEnd->SetName(names::End);
    sequence->SetName(names::Sequence);
    previous->SetName("Previous");
    central->SetName("Central");
    next->SetName("Next");
    centralFrame->SetName("CentralFrame");
    theta->SetName("SubstitutionCost");
    concatenation->SetName("ConcatenationCost");
    for (std::size_t i = 0; i < targets.size(); ++i)
    {
      phoneme->InsertNextValue(targets[i].Phoneme);
      segmentStart->InsertNextValue(targets[i].Start);
      segmentEnd->InsertNextValue(targets[i].End);
      const int chosen = result.Chosen[i];
      const synthesis::Triphone* t = chosen >= 0 ? &database[static_cast<std::size_t>(chosen)] : nullptr;
      sequence->InsertNextValue(t ? t->Sequence : "");
      previous->InsertNextValue(t ? t->Phonemes[0] : "");
      central->InsertNextValue(t ? t->Phonemes[1] : NeutralClusterName);
      next->InsertNextValue(t ? t->Phonemes[2] : "");
      centralFrame->InsertNextValue(t ? t->Frames[1] : -1);
      theta->InsertNextValue(result.SubstitutionCost[i]);
      concatenation->InsertNextValue(result.Concatenation[i]);
    }
    for (vtkAbstractArray* column : std::initializer_list<vtkAbstractArray*>{ phoneme, segmentStart, segmentEnd, sequence,
           previous, central, next, centralFrame, theta, concatenation })
    {
      report->AddColumn(column);
    }
    this->MeanCost = result.MeanCost;
    this->NumberOfSubstituted = result.Substituted;
    this->NumberOfNeutral = result.Neutral;
    this->NumberOfTriphones = static_cast<int>(targets.size());
    this->DatabaseSize = static_cast<int>(database.size());
    this->UsedStoredDatabase = stored != nullptr;
  });
}

bool vtkTriphoneSynthesizer::WriteReport(const char* fileName, const char* commandLine)
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    using namespace articulate;
    json::Value report;
    report["format"] = "articulate-synthesis";
    report["version"] = 1;
    report["method"] = this->Method == AVERAGE ? "average" : this->Method == PCA ? "pca" : "triphone";
    report["triphones"] = this->NumberOfTriphones;
    report["substituted"] = this->NumberOfSubstituted;
    report["neutral"] = this->NumberOfNeutral;
    report["mean_cost"] = this->MeanCost;
    report["database_triphones"] = this->DatabaseSize;
    report["stored_database"] = this->UsedStoredDatabase;
    report["rate"] = this->Rate;
    report["cut_off_hz"] = this->CutOff;
    report["long_pause_s"] = this->LongPause;
    report["motion_blur"] = this->MotionBlur;
    report["concatenation"] = GetConcatenationCostName(this->ConcatenationCost);
    report["candidates"] = this->MaximumCandidates;
    report["provenance"] = { { "command_line", commandLine ? commandLine : "" },
      { "toolkit", std::string("articulate ") + ARTICULATE_VERSION } };
    json::WriteFile(fileName ? fileName : "", report);
  }) != 0;
}

namespace
{
// In the order of ConcatenationCosts and of articulate::synthesis::ConcatenationCost.
constexpr const char* ConcatenationCostNames[] = { "tangent", "distance", "continuity", "signed-continuity" };
static_assert(static_cast<int>(articulate::synthesis::ConcatenationCost::SignedContinuity) ==
    vtkTriphoneSynthesizer::SIGNED_CONTINUITY,
  "the filter's costs are the kernel's");
}

const char* vtkTriphoneSynthesizer::GetConcatenationCostName(int cost)
{
  return cost >= TANGENT && cost <= SIGNED_CONTINUITY ? ConcatenationCostNames[cost] : "";
}

int vtkTriphoneSynthesizer::GetConcatenationCostFromName(const char* name)
{
  return name ? articulate::NameIndex(name, ConcatenationCostNames) : -1;
}

void vtkTriphoneSynthesizer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << this->Method << "\n";
  os << indent << "NearestClusters: " << this->NearestClusters << "\n";
  os << indent << "MaximumDistance: " << this->MaximumDistance << "\n";
  os << indent << "MaximumCandidates: " << this->MaximumCandidates << "\n";
  os << indent << "ConcatenationCost: " << this->ConcatenationCost << "\n";
  os << indent << "Rate: " << this->Rate << "\n";
  os << indent << "CutOff: " << this->CutOff << "\n";
  os << indent << "LongPause: " << this->LongPause << "\n";
  os << indent << "MotionBlur: " << this->MotionBlur << "\n";
}
