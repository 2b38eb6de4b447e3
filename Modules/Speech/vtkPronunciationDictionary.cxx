#include "vtkPronunciationDictionary.h"

#include "ArticulateDataPronunciationReductions.h"
#include "ArticulateTSV.h"
#include "EspeakSpeech.h"
#include "vtkObjectFactory.h"
#include "vtkPhonemeInventory.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <unordered_map>

vtkStandardNewMacro(vtkPronunciationDictionary);

namespace
{
// The reduced forms of function words (Data/pronunciation_reductions.tsv,
// compiled in), by word.
const std::unordered_map<std::string, std::vector<std::vector<std::string>>>& Reduced()
{
  static const auto table = [] {
    std::unordered_map<std::string, std::vector<std::vector<std::string>>> words;
    const auto t = articulate::ParseTSV(
      reinterpret_cast<const char*>(ArticulateDataPronunciationReductions), "Data/pronunciation_reductions.tsv");
    for (std::size_t r = 0; r < t.Rows.size(); ++r)
    {
      std::istringstream phones(t.Get(r, "pronunciation"));
      std::vector<std::string> pronunciation;
      for (std::string p; phones >> p;)
      {
        pronunciation.push_back(vtkPhonemeInventory::Normalize(p));
      }
      words[t.Get(r, "word")].push_back(pronunciation);
    }
    return words;
  }();
  return table;
}
} // namespace

struct vtkPronunciationDictionary::vtkInternals
{
  std::unordered_map<std::string, std::vector<std::vector<std::string>>> Words;
  std::unordered_map<std::string, std::vector<std::string>> Guessed;
};

vtkPronunciationDictionary::vtkPronunciationDictionary()
  : Internals(new vtkInternals)
{
}

vtkPronunciationDictionary::~vtkPronunciationDictionary() = default;

const char* vtkPronunciationDictionary::GetDefaultFileName()
{
  return "/usr/share/pocketsphinx/model/en-us/cmudict-en-us.dict";
}

bool vtkPronunciationDictionary::Load(const std::string& name)
{
  const std::string fileName = name.empty() ? GetDefaultFileName() : name;
  std::ifstream in(fileName);
  if (!in)
  {
    this->ErrorMessage = fileName + ": cannot open the pronunciation dictionary";
    return false;
  }
  auto internals = std::make_unique<vtkInternals>();
  internals->Words.reserve(140000); // the CMU dictionary's 135,000 words, without rehashing
  // The phone symbols as written ("AH0") -> normalized ("AH"), or "" where
  // unknown: a few dozen distinct ones for a hundred thousand lines.
  std::unordered_map<std::string, std::string> symbols;
  std::string line, word, phone;
  int lineNumber = 0;
  while (std::getline(in, line))
  {
    ++lineNumber;
    if (line.empty() || line[0] == '#' || line.compare(0, 3, ";;;") == 0)
    {
      continue;
    }
    // Whitespace-separated fields, split by hand: a stream per line cost
    // most of the loading time.
    std::size_t at = 0;
    auto next = [&line, &at](std::string& field) {
      while (at < line.size() && std::isspace(static_cast<unsigned char>(line[at])))
      {
        ++at;
      }
      const std::size_t from = at;
      while (at < line.size() && !std::isspace(static_cast<unsigned char>(line[at])))
      {
        ++at;
      }
      field.assign(line, from, at - from);
      return !field.empty();
    };
    next(word);
    // "word(2)" is the second pronunciation of "word".
    const std::size_t paren = word.find('(');
    if (paren != std::string::npos && paren > 0 && word.back() == ')')
    {
      word.erase(paren);
    }
    std::vector<std::string> phones;
    while (next(phone))
    {
      if (phone[0] == '#')
      {
        break; // comment after the pronunciation
      }
      auto known = symbols.find(phone);
      if (known == symbols.end())
      {
        const std::string symbol = vtkPhonemeInventory::Normalize(phone);
        known = symbols.emplace(phone, symbol.empty() || symbol == "SIL" ? std::string() : symbol).first;
      }
      if (known->second.empty())
      {
        this->ErrorMessage = fileName + ":" + std::to_string(lineNumber) + ": unknown phoneme '" +
          phone + "' in the pronunciation of '" + word + "'";
        return false;
      }
      phones.push_back(known->second);
    }
    if (word.empty() || phones.empty())
    {
      this->ErrorMessage =
        fileName + ":" + std::to_string(lineNumber) + ": expected 'word PHONE PHONE ...'";
      return false;
    }
    for (auto& c : word)
    {
      c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    internals->Words[word].push_back(std::move(phones));
  }
  this->Internals = std::move(internals);
  this->ErrorMessage.clear();
  this->Modified();
  return true;
}

int vtkPronunciationDictionary::GetNumberOfWords() const
{
  return static_cast<int>(this->Internals->Words.size());
}

bool vtkPronunciationDictionary::Contains(const std::string& word) const
{
  return this->Internals->Words.count(word) > 0;
}

std::vector<std::vector<std::string>> vtkPronunciationDictionary::GetPronunciations(
  const std::string& word, bool* guessed)
{
  if (guessed)
  {
    *guessed = false;
  }
  auto it = this->Internals->Words.find(word);
  if (it != this->Internals->Words.end())
  {
    auto all = it->second;
    const auto reduced = this->Reductions ? Reduced().find(word) : Reduced().end();
    for (const auto& r : reduced != Reduced().end() ? reduced->second : decltype(reduced->second){})
    {
      if (std::find(all.begin(), all.end(), r) == all.end())
      {
        all.push_back(r);
      }
    }
    return all;
  }
  if (!this->UseEspeak)
  {
    return {};
  }
  auto g = this->Internals->Guessed.find(word);
  if (g == this->Internals->Guessed.end())
  {
    std::vector<std::string> phones;
    try
    {
      for (const auto& p : articulate::TextToPhonemes(word, this->EspeakVoice))
      {
        if (p != "SIL")
        {
          phones.push_back(p);
        }
      }
    }
    catch (const std::exception& e)
    {
      vtkWarningMacro(<< e.what());
    }
    g = this->Internals->Guessed.emplace(word, phones).first;
  }
  if (g->second.empty())
  {
    return {};
  }
  if (guessed)
  {
    *guessed = true;
  }
  return { g->second };
}

std::string vtkPronunciationDictionary::Pronounce(const std::string& word)
{
  const auto all = this->GetPronunciations(word);
  std::string joined;
  if (!all.empty())
  {
    for (const auto& p : all.front())
    {
      joined += (joined.empty() ? "" : " ") + p;
    }
  }
  return joined;
}

std::vector<std::string> vtkPronunciationDictionary::SplitWords(const std::string& text)
{
  std::vector<std::string> words;
  std::string word;
  for (std::size_t i = 0; i <= text.size(); ++i)
  {
    const unsigned char c = i < text.size() ? static_cast<unsigned char>(text[i]) : ' ';
    if (std::isalnum(c) || c == '\'' || c >= 0x80)
    {
      word += static_cast<char>(c >= 0x80 ? c : std::tolower(c));
    }
    else
    {
      // Quotes around a word are punctuation, not part of it.
      while (!word.empty() && word.front() == '\'')
      {
        word.erase(word.begin());
      }
      while (!word.empty() && word.back() == '\'')
      {
        word.pop_back();
      }
      if (!word.empty())
      {
        words.push_back(word);
      }
      word.clear();
    }
  }
  return words;
}

void vtkPronunciationDictionary::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfWords: " << this->GetNumberOfWords() << "\n";
  os << indent << "UseEspeak: " << this->UseEspeak << "\n";
  os << indent << "Reductions: " << this->Reductions << "\n";
  os << indent << "EspeakVoice: " << this->EspeakVoice << "\n";
}
