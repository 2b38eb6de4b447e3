#include "vtkVisemeGroupingComparison.h"

#include "AnalysisTables.h"
#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "VisemeSubstitution.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPhonemeInventory.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <algorithm>
#include <map>
#include <sstream>

vtkStandardNewMacro(vtkVisemeGroupingComparison);

int vtkVisemeGroupingComparison::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTable* input = vtkTable::GetData(inputVector[0]);
  vtkTable* output = vtkTable::GetData(outputVector);
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    using namespace articulate;
    const auto phonemes = tables::TextColumn(input, names::Phoneme);
    const auto codeTexts = tables::TextColumn(input, names::Code);
    std::map<std::string, std::string> codeOf;
    for (std::size_t r = 0; r < phonemes.size(); ++r)
    {
      codeOf[phonemes[r]] = codeTexts[r];
    }
    vtkSmartPointer<vtkTable> groupings = vtkSmartPointer<vtkTable>::Take(vtkPhonemeInventory::NewVisemeGroupingTable());
    const auto schemes = tables::TextColumn(groupings, "Scheme");
    const auto groups = tables::IntegerColumn(groupings, "Group");
    const auto members = tables::TextColumn(groupings, "Phonemes");

    vtkNew<vtkStringArray> scheme, phonemeList, codeList;
    vtkNew<vtkIntArray> group, largest, matches;
    scheme->SetName("Scheme");
    group->SetName("Group");
    phonemeList->SetName("Phonemes");
    codeList->SetName("Codes");
    largest->SetName("LargestDistance");
    matches->SetName("Matches");
    for (std::size_t g = 0; g < schemes.size(); ++g)
    {
      std::istringstream words(members[g]);
      std::string phoneme, codes;
      std::vector<substitution::Code> present;
      while (words >> phoneme)
      {
        const auto found = codeOf.find(phoneme);
        codes += (codes.empty() ? "" : " ") + (found == codeOf.end() ? std::string("-") : found->second);
        if (found != codeOf.end())
        {
          present.push_back(substitution::ParseCode(found->second));
        }
      }
      int distance = -1;
      for (std::size_t a = 0; a < present.size(); ++a)
      {
        for (std::size_t b = a + 1; b < present.size(); ++b)
        {
          distance = std::max(distance, substitution::Distance(present[a], present[b]));
        }
      }
      scheme->InsertNextValue(schemes[g]);
      group->InsertNextValue(static_cast<int>(groups[g]));
      phonemeList->InsertNextValue(members[g]);
      codeList->InsertNextValue(codes);
      largest->InsertNextValue(distance);
      matches->InsertNextValue(distance >= 0 && distance <= this->MatchDistance ? 1 : 0);
    }
    output->Initialize();
    output->AddColumn(scheme);
    output->AddColumn(group);
    output->AddColumn(phonemeList);
    output->AddColumn(codeList);
    output->AddColumn(largest);
    output->AddColumn(matches);
  });
}

void vtkVisemeGroupingComparison::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MatchDistance: " << this->MatchDistance << "\n";
}
