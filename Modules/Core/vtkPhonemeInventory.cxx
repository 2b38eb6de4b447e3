#include "vtkPhonemeInventory.h"

#include "ArticulateArrayNames.h"
#include "ArticulateTSV.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

// Data/*.tsv compiled in by vtk_encode_string (Modules/Core/CMakeLists.txt).
#include "ArticulateDataPhonemeAliases.h"
#include "ArticulateDataPhonemes.h"
#include "ArticulateDataVisemeGroupings.h"

#include <cctype>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkPhonemeInventory);

namespace
{
struct PhonemeInfo
{
  std::string Symbol, Class, Manner, Place, IPA, Example;
  bool Voiced = false;
  bool Rounded = false;
};

struct Grouping
{
  std::string Scheme;
  int Group = 0;
  std::string Phonemes;
  int VowelContext = 0;
};

struct Tables
{
  articulate::TSVTable PhonemeRows;
  std::vector<PhonemeInfo> Phonemes;
  std::map<std::string, int> IndexOf;
  std::map<std::string, std::string> Aliases;
  std::vector<Grouping> Groupings;
  std::vector<std::string> Schemes;
};

const char* AsText(const unsigned char* data)
{
  return reinterpret_cast<const char*>(data);
}

const Tables& GetTables()
{
  static Tables tables;
  static std::once_flag once;
  std::call_once(once, [] {
    // The compiled-in tables are the project's own: a malformed one is a
    // build defect, caught by the Core tests, so parse errors throw here.
    tables.PhonemeRows = articulate::ParseTSV(AsText(ArticulateDataPhonemes), "Data/phonemes.tsv");
    const auto& t = tables.PhonemeRows;
    for (std::size_t r = 0; r < t.Rows.size(); ++r)
    {
      PhonemeInfo p;
      p.Symbol = t.Get(r, "symbol");
      p.Class = t.Get(r, "class");
      p.Manner = t.Get(r, "manner");
      p.Place = t.Get(r, "place");
      p.Voiced = t.Get(r, "voiced") == "1";
      p.Rounded = t.Get(r, "rounded") == "1";
      p.IPA = t.Get(r, "ipa");
      p.Example = t.Get(r, "example");
      tables.IndexOf[p.Symbol] = static_cast<int>(tables.Phonemes.size());
      tables.Phonemes.push_back(p);
    }
    auto aliases =
      articulate::ParseTSV(AsText(ArticulateDataPhonemeAliases), "Data/phoneme_aliases.tsv");
    for (std::size_t r = 0; r < aliases.Rows.size(); ++r)
    {
      tables.Aliases[aliases.Get(r, "alias")] = aliases.Get(r, "phoneme");
    }
    auto groupings =
      articulate::ParseTSV(AsText(ArticulateDataVisemeGroupings), "Data/viseme_groupings.tsv");
    for (std::size_t r = 0; r < groupings.Rows.size(); ++r)
    {
      Grouping g;
      g.Scheme = groupings.Get(r, "scheme");
      g.Group = std::stoi(groupings.Get(r, "group"));
      g.Phonemes = groupings.Get(r, "phonemes");
      g.VowelContext = std::stoi(groupings.Get(r, "vowel_context"));
      if (tables.Schemes.empty() || tables.Schemes.back() != g.Scheme)
      {
        tables.Schemes.push_back(g.Scheme);
      }
      tables.Groupings.push_back(g);
    }
  });
  return tables;
}

// Removes the IPA marks that refine a phone without changing which English
// phoneme it is: length, aspiration, palatalization, labialization, velarization,
// stress, syllabicity, nasalization, dental and unreleased marks.
std::string StripDiacritics(const std::string& label)
{
  static const std::vector<std::string> marks = { "\u02D0", "\u02D1", "\u02B0", "\u02B2",
    "\u02B7", "\u02E0", "\u02C8", "\u02CC", "\u0329", "\u030D", "\u0303", "\u032A", "\u031A",
    "\u0325", "\u032F" };
  std::string s = label;
  for (const auto& m : marks)
  {
    for (std::size_t pos = s.find(m); pos != std::string::npos; pos = s.find(m))
    {
      s.erase(pos, m.size());
    }
  }
  return s;
}

const PhonemeInfo* Find(const std::string& label)
{
  const std::string symbol = vtkPhonemeInventory::Normalize(label);
  if (symbol.empty())
  {
    return nullptr;
  }
  const auto& t = GetTables();
  return &t.Phonemes[t.IndexOf.at(symbol)];
}
} // namespace

int vtkPhonemeInventory::GetNumberOfPhonemes()
{
  return static_cast<int>(GetTables().Phonemes.size());
}

std::string vtkPhonemeInventory::GetPhoneme(int i)
{
  const auto& p = GetTables().Phonemes;
  return (i >= 0 && i < static_cast<int>(p.size())) ? p[i].Symbol : std::string();
}

int vtkPhonemeInventory::GetPhonemeIndex(const std::string& symbol)
{
  const auto& t = GetTables();
  auto it = t.IndexOf.find(symbol);
  return it == t.IndexOf.end() ? -1 : it->second;
}

std::string vtkPhonemeInventory::Normalize(const std::string& label)
{
  const auto& t = GetTables();
  // Trim white space.
  std::size_t b = label.find_first_not_of(" \t\r\n");
  if (b == std::string::npos)
  {
    return articulate::SilenceName;
  }
  std::size_t e = label.find_last_not_of(" \t\r\n");
  const std::string s = label.substr(b, e - b + 1);

  // ARPAbet in any case, stress digit (0, 1, 2) stripped: "AA1", "aa", "ih0".
  bool ascii = true;
  for (unsigned char c : s)
  {
    ascii = ascii && c < 0x80;
  }
  if (ascii)
  {
    std::string upper;
    for (unsigned char c : s)
    {
      upper += static_cast<char>(std::toupper(c));
    }
    std::string stem = upper;
    if (stem.size() > 1 && std::isdigit(static_cast<unsigned char>(stem.back())) &&
      std::isalpha(static_cast<unsigned char>(stem[stem.size() - 2])))
    {
      stem.pop_back();
    }
    if (t.IndexOf.count(stem))
    {
      return stem;
    }
    // TIMIT/Sphinx extras are upper case in the alias table.
    auto it = t.Aliases.find(stem);
    if (it != t.Aliases.end())
    {
      return it->second;
    }
  }
  // Exact alias (IPA is case sensitive: "i" is IY, not a TIMIT symbol).
  auto it = t.Aliases.find(s);
  if (it != t.Aliases.end())
  {
    return it->second;
  }
  const std::string bare = StripDiacritics(s);
  if (bare != s && !bare.empty())
  {
    it = t.Aliases.find(bare);
    if (it != t.Aliases.end())
    {
      return it->second;
    }
    std::string upper;
    for (unsigned char c : bare)
    {
      upper += static_cast<char>(c < 0x80 ? std::toupper(c) : c);
    }
    if (t.IndexOf.count(upper))
    {
      return upper;
    }
  }
  return std::string();
}

bool vtkPhonemeInventory::IsKnown(const std::string& label)
{
  return !Normalize(label).empty();
}

std::string vtkPhonemeInventory::GetClass(const std::string& label)
{
  const PhonemeInfo* p = Find(label);
  return p ? p->Class : std::string();
}

std::string vtkPhonemeInventory::GetManner(const std::string& label)
{
  const PhonemeInfo* p = Find(label);
  return p ? p->Manner : std::string();
}

std::string vtkPhonemeInventory::GetPlace(const std::string& label)
{
  const PhonemeInfo* p = Find(label);
  return p ? p->Place : std::string();
}

std::string vtkPhonemeInventory::GetIPA(const std::string& label)
{
  const PhonemeInfo* p = Find(label);
  return p ? p->IPA : std::string();
}

bool vtkPhonemeInventory::IsVowel(const std::string& label)
{
  return GetClass(label) == "vowel";
}

bool vtkPhonemeInventory::IsConsonant(const std::string& label)
{
  return GetClass(label) == "consonant";
}

bool vtkPhonemeInventory::IsSilence(const std::string& label)
{
  return GetClass(label) == "silence";
}

bool vtkPhonemeInventory::IsVoiced(const std::string& label)
{
  const PhonemeInfo* p = Find(label);
  return p && p->Voiced;
}

bool vtkPhonemeInventory::IsRounded(const std::string& label)
{
  const PhonemeInfo* p = Find(label);
  return p && p->Rounded;
}

vtkTable* vtkPhonemeInventory::NewInventoryTable()
{
  const auto& t = GetTables().PhonemeRows;
  vtkTable* table = vtkTable::New();
  for (std::size_t c = 0; c < t.Header.size(); ++c)
  {
    vtkNew<vtkStringArray> column;
    column->SetName(t.Header[c].c_str());
    for (const auto& row : t.Rows)
    {
      column->InsertNextValue(row[c]);
    }
    table->AddColumn(column);
  }
  return table;
}

vtkTable* vtkPhonemeInventory::NewVisemeGroupingTable()
{
  vtkTable* table = vtkTable::New();
  vtkNew<vtkStringArray> scheme;
  scheme->SetName("Scheme");
  vtkNew<vtkIntArray> group;
  group->SetName("Group");
  vtkNew<vtkStringArray> phonemes;
  phonemes->SetName("Phonemes");
  vtkNew<vtkIntArray> context;
  context->SetName("VowelContext");
  for (const auto& g : GetTables().Groupings)
  {
    scheme->InsertNextValue(g.Scheme);
    group->InsertNextValue(g.Group);
    phonemes->InsertNextValue(g.Phonemes);
    context->InsertNextValue(g.VowelContext);
  }
  table->AddColumn(scheme);
  table->AddColumn(group);
  table->AddColumn(phonemes);
  table->AddColumn(context);
  return table;
}

int vtkPhonemeInventory::GetNumberOfGroupingSchemes()
{
  return static_cast<int>(GetTables().Schemes.size());
}

std::string vtkPhonemeInventory::GetGroupingScheme(int i)
{
  const auto& s = GetTables().Schemes;
  return (i >= 0 && i < static_cast<int>(s.size())) ? s[i] : std::string();
}

int vtkPhonemeInventory::GetVisemeGroup(const std::string& scheme, const std::string& label)
{
  const auto& t = GetTables();
  bool schemeFound = false;
  const std::string symbol = Normalize(label);
  for (const auto& g : t.Groupings)
  {
    if (g.Scheme != scheme)
    {
      continue;
    }
    schemeFound = true;
    std::istringstream members(g.Phonemes);
    std::string m;
    while (members >> m)
    {
      if (m == symbol)
      {
        return g.Group;
      }
    }
  }
  return schemeFound ? 0 : -1;
}

void vtkPhonemeInventory::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfPhonemes: " << GetNumberOfPhonemes() << "\n";
  os << indent << "NumberOfGroupingSchemes: " << GetNumberOfGroupingSchemes() << "\n";
}
