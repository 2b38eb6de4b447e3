#include "ModelFolder.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateCorpusLayout.h"
#include "IdentityFit.h"
#include "vtkCoefficientTableReader.h"
#include "vtkNew.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace articulate
{
std::string ModelMeshOf(const std::string& model)
{
  return std::filesystem::is_directory(model) ? layout::ModelMesh(model) : model;
}

std::vector<double> NeutralCoefficientsOf(const std::string& model, int components, std::string& note)
{
  note.clear();
  const std::string file = layout::Coefficients(model);
  if (!std::filesystem::is_directory(model) || !std::filesystem::exists(file))
  {
    note = "no coefficients.tsv beside the model: its mean is taken as the neutral face";
    return {};
  }
  vtkNew<vtkCoefficientTableReader> table;
  QuietMessages(table); // its failure is the one exception below
  table->SetFileName(file.c_str());
  table->Update();
  if (*table->GetErrorMessage())
  {
    throw std::runtime_error(table->GetErrorMessage());
  }
  try
  {
    return SilentMeanCoefficients(table->GetOutput(), std::min(components, table->GetNumberOfCoefficients()));
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error(file + ": " + e.what());
  }
}

bool CopyModelCoefficients(const std::string& model, const std::string& folder)
{
  if (!std::filesystem::is_directory(model) || !std::filesystem::exists(layout::Coefficients(model)))
  {
    return false;
  }
  std::filesystem::copy_file(layout::Coefficients(model), layout::Coefficients(folder));
  return true;
}
}
