#include "vtkSubstitutionGraph.h"

#include "AnalysisTables.h"
#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "VisemeSubstitution.h"
#include "vtkDataSetAttributes.h"
#include "vtkDirectedGraph.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMutableDirectedGraph.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <map>
#include <stdexcept>

vtkStandardNewMacro(vtkSubstitutionGraph);

vtkSubstitutionGraph::vtkSubstitutionGraph() = default;

int vtkSubstitutionGraph::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
  return 1;
}

int vtkSubstitutionGraph::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTable* input = vtkTable::GetData(inputVector[0]);
  vtkDirectedGraph* output = vtkDirectedGraph::GetData(outputVector);
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    using namespace articulate;
    const std::vector<std::string> phonemes = tables::TextColumn(input, names::Phoneme);
    const std::vector<std::string> codeTexts = tables::TextColumn(input, names::Code);
    std::vector<substitution::Code> codes;
    std::vector<std::string> members;
    std::map<std::string, std::size_t> index;
    std::size_t length = 0;
    for (std::size_t r = 0; r < codeTexts.size(); ++r)
    {
      const substitution::Code code = substitution::ParseCode(codeTexts[r]);
      if (length && code.size() != length)
      {
        throw std::runtime_error("the codes of " + phonemes[r] + " (" + codeTexts[r] + ") and of the rows before it differ in length");
      }
      length = code.size();
      auto found = index.find(codeTexts[r]);
      if (found == index.end())
      {
        found = index.emplace(codeTexts[r], codes.size()).first;
        codes.push_back(code);
        members.emplace_back();
      }
      std::string& list = members[found->second];
      list += (list.empty() ? "" : " ") + phonemes[r];
    }
    if (codes.empty())
    {
      throw std::runtime_error("the viseme table has no rows");
    }
    const std::string neutral(length, '0');
    if (!index.count(neutral))
    {
      codes.emplace_back(length, 0);
      members.emplace_back(NeutralClusterName);
    }

    vtkNew<vtkMutableDirectedGraph> graph;
    vtkNew<vtkStringArray> codeArray;
    codeArray->SetName(names::Code);
    vtkNew<vtkStringArray> memberArray;
    memberArray->SetName("Phonemes");
    for (std::size_t v = 0; v < codes.size(); ++v)
    {
      graph->AddVertex();
      codeArray->InsertNextValue(substitution::CodeString(codes[v]));
      memberArray->InsertNextValue(members[v]);
    }
    graph->GetVertexData()->AddArray(codeArray);
    graph->GetVertexData()->AddArray(memberArray);
    vtkNew<vtkIntArray> cost;
    cost->SetName("Cost");
    for (const auto& edge : substitution::Edges(codes))
    {
      graph->AddEdge(static_cast<vtkIdType>(edge.From), static_cast<vtkIdType>(edge.To));
      cost->InsertNextValue(edge.Cost);
    }
    graph->GetEdgeData()->AddArray(cost);
    if (!output->CheckedShallowCopy(graph))
    {
      throw std::runtime_error("the substitution graph is not a valid directed graph");
    }
  });
}

void vtkSubstitutionGraph::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
