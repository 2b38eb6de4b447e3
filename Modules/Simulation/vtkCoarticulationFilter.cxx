#include "vtkCoarticulationFilter.h"

#include "ArticulateArrayNames.h"
#include "CoarticulationModel.h"
#include "PhonemeSegmentTable.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkTable.h"

#include <cmath>

vtkStandardNewMacro(vtkCoarticulationFilter);

int vtkCoarticulationFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTable* input = vtkTable::GetData(inputVector[0], 0);
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  try
  {
    auto segments = articulate::TableToSegments(input);
    articulate::UtteranceStyle style;
    style.Strength = this->Strength;
    style.Jitter = this->Jitter;
    style.Seed = this->Seed;
    const articulate::CoarticulationModel model(segments, style);
    const double start = segments.front().Start;
    const int count = static_cast<int>(std::floor((segments.back().End - start) * this->SampleRate)) + 1;
    vtkNew<vtkDoubleArray> time;
    time->SetName(articulate::names::Time);
    output->Initialize();
    output->AddColumn(time);
    vtkDoubleArray* columns[articulate::NumberOfArticulatoryParameters];
    for (int p = 0; p < articulate::NumberOfArticulatoryParameters; ++p)
    {
      vtkNew<vtkDoubleArray> column;
      column->SetName(articulate::ArticulatoryParameterName(p));
      output->AddColumn(column);
      columns[p] = column;
    }
    const auto samples = model.Sample(start, this->SampleRate, count);
    for (int i = 0; i < count; ++i)
    {
      time->InsertNextValue(start + i / this->SampleRate);
      for (int p = 0; p < articulate::NumberOfArticulatoryParameters; ++p)
      {
        columns[p]->InsertNextValue(samples[static_cast<std::size_t>(i)][p]);
      }
    }
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}

void vtkCoarticulationFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SampleRate: " << this->SampleRate << "\n";
  os << indent << "Strength: " << this->Strength << "\n";
  os << indent << "Jitter: " << this->Jitter << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
}
