#include "vtkTriphoneDatabase.h"

#include "ArticulateAlgorithmErrors.h"
#include "TriphoneDatabase.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkTable.h"

#include <set>
#include <stdexcept>

vtkStandardNewMacro(vtkTriphoneDatabase);

vtkTriphoneDatabase::vtkTriphoneDatabase()
{
  this->SetNumberOfInputPorts(2);
}

int vtkTriphoneDatabase::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkTriphoneDatabase::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTable* coefficients = vtkTable::GetData(inputVector[0]);
  vtkTable* visemes = vtkTable::GetData(inputVector[1]);
  vtkTable* output = vtkTable::GetData(outputVector);
  this->NumberOfTriphones = 0;
  this->NumberOfSequences = 0;
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    using namespace articulate;
    if (!coefficients)
    {
      throw std::runtime_error("vtkTriphoneDatabase: no coefficient table (port 0)");
    }
    const std::vector<synthesis::Triphone> triphones = synthesis::BuildTriphones(synthesis::FrameRowsOf(coefficients));
    if (triphones.empty())
    {
      throw std::runtime_error("the coefficient table holds no triphone (are its frames labelled? articulate label)");
    }
    synthesis::TriphonesToTable(
      triphones, visemes ? synthesis::CodesOf(visemes) : std::map<std::string, std::vector<int>>(), output);
    std::set<std::string> sequences;
    for (const auto& t : triphones)
    {
      sequences.insert(t.Sequence);
    }
    this->NumberOfTriphones = static_cast<int>(triphones.size());
    this->NumberOfSequences = static_cast<int>(sequences.size());
  });
}

void vtkTriphoneDatabase::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfTriphones: " << this->NumberOfTriphones << "\n";
}
