#include "vtkVisemeStarAnalysis.h"

#include "AnalysisTables.h"
#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "StarAnalysis.h"
#include "VisemeSubstitution.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <algorithm>
#include <stdexcept>

vtkStandardNewMacro(vtkVisemeStarAnalysis);

vtkVisemeStarAnalysis::vtkVisemeStarAnalysis()
{
  this->SetNumberOfOutputPorts(3);
}

void vtkVisemeStarAnalysis::AddTip(vtkIdType row)
{
  this->Tips.push_back(row);
  this->Modified();
}

void vtkVisemeStarAnalysis::RemoveAllTips()
{
  this->Tips.clear();
  this->Modified();
}

namespace
{
template <typename ArrayType>
vtkSmartPointer<ArrayType> NamedColumn(const std::string& name)
{
  auto column = vtkSmartPointer<ArrayType>::New();
  column->SetName(name.c_str());
  return column;
}

/// The coordinate-wise median of the rows labelled SIL.
Eigen::RowVectorXd NeutralCentre(const Eigen::MatrixXd& coordinates, const std::vector<std::string>& phonemes)
{
  std::vector<Eigen::Index> silent;
  for (std::size_t r = 0; r < phonemes.size(); ++r)
  {
    if (phonemes[r] == articulate::SilenceName)
    {
      silent.push_back(static_cast<Eigen::Index>(r));
    }
  }
  if (silent.empty())
  {
    throw std::runtime_error("no row is labelled SIL: the neutral origin needs silent frames");
  }
  Eigen::RowVectorXd centre(coordinates.cols());
  std::vector<double> values(silent.size());
  for (Eigen::Index c = 0; c < coordinates.cols(); ++c)
  {
    for (std::size_t i = 0; i < silent.size(); ++i)
    {
      values[i] = coordinates(silent[i], c);
    }
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2), values.end());
    centre(c) = values[values.size() / 2];
  }
  return centre;
}

/// Output 0: PIT first, then the phonemes by code and name.
void FillVisemeTable(const std::vector<articulate::star::PhonemeSpread>& spreads, std::size_t branches, vtkTable* table)
{
  using namespace articulate;
  std::vector<star::PhonemeSpread> rows = spreads;
  std::sort(rows.begin(), rows.end(), [](const star::PhonemeSpread& a, const star::PhonemeSpread& b) {
    return std::make_pair(substitution::CodeString(a.Code), a.Phoneme) < std::make_pair(substitution::CodeString(b.Code), b.Phoneme);
  });
  star::PhonemeSpread neutral;
  neutral.Phoneme = NeutralClusterName;
  neutral.Spread.assign(branches, 0.0);
  neutral.OnAxis.assign(branches, 0);
  neutral.Code.assign(branches, 0);
  rows.insert(rows.begin(), neutral);

  auto phoneme = NamedColumn<vtkStringArray>(names::Phoneme);
  auto code = NamedColumn<vtkStringArray>(names::Code);
  auto samples = NamedColumn<vtkIntArray>("Samples");
  table->Initialize();
  table->AddColumn(phoneme);
  table->AddColumn(code);
  table->AddColumn(samples);
  std::vector<vtkSmartPointer<vtkDoubleArray>> spread;
  std::vector<vtkSmartPointer<vtkIntArray>> onAxis;
  for (std::size_t b = 0; b < branches; ++b)
  {
    spread.push_back(NamedColumn<vtkDoubleArray>("Spread" + std::to_string(b + 1)));
    table->AddColumn(spread.back());
  }
  for (std::size_t b = 0; b < branches; ++b)
  {
    onAxis.push_back(NamedColumn<vtkIntArray>("OnBranch" + std::to_string(b + 1)));
    table->AddColumn(onAxis.back());
  }
  for (const auto& row : rows)
  {
    phoneme->InsertNextValue(row.Phoneme);
    code->InsertNextValue(substitution::CodeString(row.Code));
    samples->InsertNextValue(static_cast<int>(row.Samples));
    for (std::size_t b = 0; b < branches; ++b)
    {
      spread[b]->InsertNextValue(row.Spread[b]);
      onAxis[b]->InsertNextValue(static_cast<int>(row.OnAxis[b]));
    }
  }
}
} // namespace

int vtkVisemeStarAnalysis::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTable* input = vtkTable::GetData(inputVector[0]);
  vtkTable* visemeOutput = vtkTable::GetData(outputVector, 0);
  vtkTable* branchOutput = vtkTable::GetData(outputVector, 1);
  vtkTable* sampleOutput = vtkTable::GetData(outputVector, 2);
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    using namespace articulate;
    Eigen::MatrixXd coordinates = tables::NumberedColumns(input, this->InputColumnPrefix);
    const std::vector<std::string> phonemes = tables::TextColumn(input, names::Phoneme);
    const std::vector<long long> isViseme = tables::IntegerColumn(input, names::IsViseme);
    if (!coordinates.allFinite())
    {
      throw std::runtime_error("the embedding holds a value that is not a finite number");
    }
    if (this->Origin == ORIGIN_NEUTRAL)
    {
      coordinates.rowwise() -= NeutralCentre(coordinates, phonemes);
    }
    // The branches are sought among the rows LLE embedded (the homogeneous
    // subsample); the rows placed out of sample pile up where their kept
    // neighbours are and would count many times.
    std::vector<Eigen::Index> sampleRows;
    const bool haveRetained = input->GetColumnByName(names::Retained) != nullptr;
    const auto retained = haveRetained ? tables::IntegerColumn(input, names::Retained) : std::vector<long long>();
    for (Eigen::Index r = 0; r < coordinates.rows(); ++r)
    {
      if (!haveRetained || retained[static_cast<std::size_t>(r)])
      {
        sampleRows.push_back(r);
      }
    }
    Eigen::MatrixXd samples(static_cast<Eigen::Index>(sampleRows.size()), coordinates.cols());
    for (std::size_t i = 0; i < sampleRows.size(); ++i)
    {
      samples.row(static_cast<Eigen::Index>(i)) = coordinates.row(sampleRows[i]);
    }
    star::Branches branches;
    if (this->Tips.empty())
    {
      star::Parameters parameters;
      parameters.MinimumTipAngle = this->MinimumTipAngle;
      parameters.MinimumTipRadius = this->MinimumTipRadius;
      parameters.MinimumBranchSamples = this->MinimumBranchSamples;
      parameters.MaximumBranches = this->MaximumBranches;
      parameters.PeakNeighbors = this->PeakNeighbors;
      parameters.PeakHops = this->PeakHops;
      branches = star::FindBranches(samples, parameters);
      for (Eigen::Index& tip : branches.Tips)
      {
        tip = sampleRows[static_cast<std::size_t>(tip)]; // back to the input's rows
      }
    }
    else
    {
      branches = star::BranchesOfTips(coordinates, std::vector<Eigen::Index>(this->Tips.begin(), this->Tips.end()));
      star::MeasureSupport(samples, branches);
    }
    this->NumberOfBranches = static_cast<int>(branches.Tips.size());

    std::vector<Eigen::Index> visemeRows;
    std::vector<std::string> visemePhonemes;
    for (std::size_t r = 0; r < phonemes.size(); ++r)
    {
      if (isViseme[r] && !phonemes[r].empty())
      {
        visemeRows.push_back(static_cast<Eigen::Index>(r));
        visemePhonemes.push_back(phonemes[r]);
      }
    }
    if (visemeRows.empty())
    {
      throw std::runtime_error("no row is a labelled viseme (IsViseme): are the frames labelled? (articulate label)");
    }
    Eigen::MatrixXd visemes(static_cast<Eigen::Index>(visemeRows.size()), coordinates.cols());
    for (std::size_t i = 0; i < visemeRows.size(); ++i)
    {
      visemes.row(static_cast<Eigen::Index>(i)) = coordinates.row(visemeRows[i]);
    }
    const auto spreads = star::MeasureSpreads(branches, visemes, visemePhonemes, this->Quantization);
    FillVisemeTable(spreads, branches.Tips.size(), visemeOutput);

    // Output 1: the branches.
    branchOutput->Initialize();
    auto branch = NamedColumn<vtkIntArray>(names::Branch);
    auto tipRow = NamedColumn<vtkIdTypeArray>("TipRow");
    auto tipSequence = NamedColumn<vtkStringArray>("TipSequence");
    auto tipFrame = NamedColumn<vtkIdTypeArray>("TipFrame");
    auto tipPhoneme = NamedColumn<vtkStringArray>("TipPhoneme");
    auto length = NamedColumn<vtkDoubleArray>("Length");
    auto support = NamedColumn<vtkIdTypeArray>("Support");
    const bool haveSequence = input->GetColumnByName(names::Sequence) != nullptr;
    const bool haveFrame = input->GetColumnByName(names::Frame) != nullptr;
    const auto sequences = haveSequence ? tables::TextColumn(input, names::Sequence) : std::vector<std::string>();
    const auto frames = haveFrame ? tables::IntegerColumn(input, names::Frame) : std::vector<long long>();
    for (std::size_t b = 0; b < branches.Tips.size(); ++b)
    {
      const auto row = static_cast<std::size_t>(branches.Tips[b]);
      branch->InsertNextValue(static_cast<int>(b + 1));
      tipRow->InsertNextValue(static_cast<vtkIdType>(row));
      tipSequence->InsertNextValue(haveSequence ? sequences[row] : "");
      tipFrame->InsertNextValue(haveFrame ? static_cast<vtkIdType>(frames[row]) : -1);
      tipPhoneme->InsertNextValue(phonemes[row]);
      length->InsertNextValue(branches.Lengths(static_cast<Eigen::Index>(b)));
      support->InsertNextValue(static_cast<vtkIdType>(branches.Support[b]));
    }
    for (vtkAbstractArray* column :
      std::initializer_list<vtkAbstractArray*>{ branch, tipRow, tipSequence, tipFrame, tipPhoneme, length, support })
    {
      branchOutput->AddColumn(column);
    }

    // Output 2: every row's projection (Fig. 10.8).
    sampleOutput->ShallowCopy(input);
    auto rowBranch = NamedColumn<vtkIntArray>(names::Branch);
    auto rowPosition = NamedColumn<vtkDoubleArray>(names::BranchPosition);
    for (Eigen::Index r = 0; r < coordinates.rows(); ++r)
    {
      int axis = -1;
      double position = 0.0;
      star::Project(branches, coordinates.row(r), axis, position);
      rowBranch->InsertNextValue(axis + 1);
      rowPosition->InsertNextValue(position);
    }
    sampleOutput->RemoveColumnByName(names::Branch);
    sampleOutput->RemoveColumnByName(names::BranchPosition);
    sampleOutput->AddColumn(rowBranch);
    sampleOutput->AddColumn(rowPosition);
  });
}

void vtkVisemeStarAnalysis::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Quantization: " << this->Quantization << "\n";
  os << indent << "MinimumTipAngle: " << this->MinimumTipAngle << "\n";
  os << indent << "MinimumTipRadius: " << this->MinimumTipRadius << "\n";
  os << indent << "MinimumBranchSamples: " << this->MinimumBranchSamples << "\n";
  os << indent << "MaximumBranches: " << this->MaximumBranches << "\n";
  os << indent << "PeakNeighbors: " << this->PeakNeighbors << "\n";
  os << indent << "PeakHops: " << this->PeakHops << "\n";
  os << indent << "Origin: " << this->Origin << "\n";
  os << indent << "Tips: " << this->Tips.size() << " given\n";
  os << indent << "InputColumnPrefix: " << this->InputColumnPrefix << "\n";
}
