#include "vtkCorpusTriphones.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateCorpusLayout.h"
#include "vtkCoefficientTableReader.h"
#include "vtkDelimitedTableReader.h"
#include "vtkDelimitedTableWriter.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkTriphoneDatabase.h"

#include <fstream>
#include <stdexcept>

vtkStandardNewMacro(vtkCorpusTriphones);

bool vtkCorpusTriphones::Run()
{
  this->WrittenFile.clear();
  this->CodesFile.clear();
  this->NumberOfTriphones = this->NumberOfSequences = 0;
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    const std::string model = this->ModelDirectory.empty() ? layout::ModelFolder(this->Corpus) : this->ModelDirectory;
    const std::string visemeTable = layout::VisemeTable(
      this->AnalysisDirectory.empty() ? layout::AnalysisFolder(this->Corpus) : this->AnalysisDirectory);
    const std::string file = this->OutputFileName.empty() ? layout::TriphoneDatabase(model) : this->OutputFileName;
    CheckOutputAgainstInputs(file, { layout::Coefficients(model), visemeTable });
    vtkNew<vtkCoefficientTableReader> coefficients;
    coefficients->SetFileName(layout::Coefficients(model).c_str());
    vtkNew<vtkDelimitedTableReader> visemes;
    visemes->SetFileName(visemeTable.c_str());
    visemes->AddTextColumn(names::Code);
    visemes->AddTextColumn(names::Phoneme);
    vtkNew<vtkTriphoneDatabase> database;
    database->SetCoefficientsConnection(coefficients->GetOutputPort());
    const bool coded = static_cast<bool>(std::ifstream(visemeTable));
    if (coded)
    {
      database->SetVisemeTableConnection(visemes->GetOutputPort());
    }
    vtkNew<vtkDelimitedTableWriter> writer;
    writer->SetInputConnection(database->GetOutputPort());
    writer->SetFileName(file.c_str());
    for (vtkObject* object : { static_cast<vtkObject*>(coefficients), static_cast<vtkObject*>(visemes),
           static_cast<vtkObject*>(database), static_cast<vtkObject*>(writer) })
    {
      QuietMessages(object);
    }
    if (!writer->Write())
    {
      // The first stage that failed says why.
      for (const char* error : { coefficients->GetErrorMessage(), visemes->GetErrorMessage(),
             database->GetErrorMessage(), writer->GetErrorMessage() })
      {
        if (*error)
        {
          throw std::runtime_error(error);
        }
      }
      throw std::runtime_error(file + ": not written");
    }
    this->WrittenFile = file;
    this->CodesFile = coded ? visemeTable : "";
    this->NumberOfTriphones = database->GetNumberOfTriphones();
    this->NumberOfSequences = database->GetNumberOfSequences();
  }) != 0;
}

void vtkCorpusTriphones::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutputFileName: " << this->OutputFileName << "\n";
}
