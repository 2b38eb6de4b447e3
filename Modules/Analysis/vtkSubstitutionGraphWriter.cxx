#include "vtkSubstitutionGraphWriter.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateJSON.h"
#include "vtkAlgorithmOutput.h"
#include "vtkDataSetAttributes.h"
#include "vtkDirectedGraph.h"
#include "vtkEdgeListIterator.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStringArray.h"

#include <sstream>
#include <stdexcept>

vtkStandardNewMacro(vtkSubstitutionGraphWriter);

vtkSubstitutionGraphWriter::vtkSubstitutionGraphWriter()
{
  this->SetNumberOfOutputPorts(0);
}

bool vtkSubstitutionGraphWriter::Write()
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    vtkAlgorithmOutput* connection = this->GetInputConnection(0, 0);
    if (!connection || this->FileName.empty())
    {
      throw std::runtime_error("vtkSubstitutionGraphWriter: no input or no FileName");
    }
    connection->GetProducer()->Update(connection->GetIndex());
    auto* graph = vtkDirectedGraph::SafeDownCast(connection->GetProducer()->GetOutputDataObject(connection->GetIndex()));
    auto* codes = graph ? vtkStringArray::SafeDownCast(graph->GetVertexData()->GetAbstractArray(articulate::names::Code)) : nullptr;
    auto* members = graph ? vtkStringArray::SafeDownCast(graph->GetVertexData()->GetAbstractArray("Phonemes")) : nullptr;
    auto* costs = graph ? vtkIntArray::SafeDownCast(graph->GetEdgeData()->GetAbstractArray("Cost")) : nullptr;
    if (!codes || !members || !costs)
    {
      throw std::runtime_error(this->FileName + ": the input is not a substitution graph (Code, Phonemes, Cost)");
    }
    const std::size_t dot = this->FileName.rfind('.');
    const std::string extension = dot == std::string::npos ? "" : this->FileName.substr(dot + 1);
    std::ostringstream out;
    vtkNew<vtkEdgeListIterator> edges;
    graph->GetEdges(edges);
    if (extension == "dot")
    {
      out << "digraph substitution {\n  // Thesis 10.3: an edge A -> B lets B's instances stand in for A's, at its cost.\n";
      for (vtkIdType v = 0; v < graph->GetNumberOfVertices(); ++v)
      {
        out << "  n" << v << " [label=\"" << codes->GetValue(v) << "\\n" << members->GetValue(v) << "\"];\n";
      }
      while (edges->HasNext())
      {
        const vtkEdgeType edge = edges->Next();
        const int cost = costs->GetValue(edge.Id);
        out << "  n" << edge.Source << " -> n" << edge.Target << " [label=\"" << cost << "\""
            << (cost > 1 ? ", style=dashed" : "") << "];\n";
      }
      out << "}\n";
    }
    else if (extension == "json")
    {
      articulate::json::Value document;
      document["nodes"] = articulate::json::Value::array();
      for (vtkIdType v = 0; v < graph->GetNumberOfVertices(); ++v)
      {
        document["nodes"].push_back({ { "code", codes->GetValue(v) }, { "phonemes", members->GetValue(v) } });
      }
      document["edges"] = articulate::json::Value::array();
      while (edges->HasNext())
      {
        const vtkEdgeType edge = edges->Next();
        document["edges"].push_back({ { "from", edge.Source }, { "to", edge.Target }, { "cost", costs->GetValue(edge.Id) } });
      }
      articulate::json::WriteFile(this->FileName, document);
      return;
    }
    else
    {
      throw std::runtime_error(this->FileName + ": unknown format (the name must end in .dot or .json)");
    }
    articulate::WriteFileAtomically(this->FileName, out.str());
  }) != 0;
}

void vtkSubstitutionGraphWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
