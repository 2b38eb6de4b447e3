#include "vtkCorpusSentences.h"

#include "ArticulateTSV.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include "ArticulateDataCorpusSentences.h"

#include <cstdio>
#include <mutex>
#include <vector>

vtkStandardNewMacro(vtkCorpusSentences);

namespace
{
struct Sentence
{
  std::string Set;
  int Number;
  std::string Text;
};

const std::vector<Sentence>& All()
{
  static std::vector<Sentence> all;
  static std::once_flag once;
  std::call_once(once, [] {
    const auto tsv = articulate::ParseTSV(
      reinterpret_cast<const char*>(ArticulateDataCorpusSentences), "Data/corpus_sentences.tsv");
    for (std::size_t r = 0; r < tsv.Rows.size(); ++r)
    {
      all.push_back({ tsv.Get(r, "set"), std::stoi(tsv.Get(r, "number")), tsv.Get(r, "text") });
    }
  });
  return all;
}

// The lip-reading test's sentences are not part of the corpus ("all").
constexpr const char* PerceptionSet = "perception";

std::vector<const Sentence*> Select(const std::string& set)
{
  std::vector<const Sentence*> out;
  for (const auto& s : All())
  {
    if (set == "all" ? s.Set != PerceptionSet : s.Set == set)
    {
      out.push_back(&s);
    }
  }
  return out;
}
} // namespace

bool vtkCorpusSentences::IsSet(const std::string& set)
{
  return set == "short" || set == "long-a" || set == "long-b" || set == "all" || set == PerceptionSet;
}

int vtkCorpusSentences::GetNumberOfSentences(const std::string& set)
{
  return IsSet(set) ? static_cast<int>(Select(set).size()) : 0;
}

std::string vtkCorpusSentences::GetSentence(const std::string& set, int i)
{
  const auto s = IsSet(set) ? Select(set) : std::vector<const Sentence*>();
  return i >= 0 && i < static_cast<int>(s.size()) ? s[static_cast<std::size_t>(i)]->Text : std::string();
}

std::string vtkCorpusSentences::GetSentenceId(const std::string& set, int i)
{
  const auto s = IsSet(set) ? Select(set) : std::vector<const Sentence*>();
  if (i < 0 || i >= static_cast<int>(s.size()))
  {
    return std::string();
  }
  char id[32];
  std::snprintf(id, sizeof(id), "%s-%02d", s[static_cast<std::size_t>(i)]->Set.c_str(),
    s[static_cast<std::size_t>(i)]->Number);
  return id;
}

vtkTable* vtkCorpusSentences::NewSentenceTable(const std::string& set)
{
  vtkTable* table = vtkTable::New();
  vtkNew<vtkStringArray> sets;
  sets->SetName("Set");
  vtkNew<vtkIntArray> numbers;
  numbers->SetName("Number");
  vtkNew<vtkStringArray> texts;
  texts->SetName("Text");
  for (const auto* s : IsSet(set) ? Select(set) : std::vector<const Sentence*>())
  {
    sets->InsertNextValue(s->Set);
    numbers->InsertNextValue(s->Number);
    texts->InsertNextValue(s->Text);
  }
  table->AddColumn(sets);
  table->AddColumn(numbers);
  table->AddColumn(texts);
  return table;
}

void vtkCorpusSentences::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfSentences(all): " << GetNumberOfSentences("all") << "\n";
}
