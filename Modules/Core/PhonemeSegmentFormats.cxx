#include "PhonemeSegmentFormats.h"

#include "ArticulateArrayNames.h"
#include "vtkPhonemeInventory.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

namespace articulate
{
namespace
{
std::string Where(const std::string& source, int line)
{
  return line > 0 ? source + ":" + std::to_string(line) : source;
}

std::string Lower(std::string s)
{
  for (auto& c : s)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return s;
}

bool EndsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Strict number parsing: the whole token must be a finite number.
bool ParseNumber(const std::string& token, double& value)
{
  if (token.empty())
  {
    return false;
  }
  const char* begin = token.data();
  const char* end = begin + token.size();
  if (*begin == '+')
  {
    ++begin;
  }
  auto result = std::from_chars(begin, end, value);
  if (result.ec == std::errc() && value == 0.0)
  {
    value = 0.0; // -0 (praatio writes it) is 0
  }
  return result.ec == std::errc() && result.ptr == end && std::isfinite(value);
}

bool ParseInteger(const std::string& token, long long& value)
{
  const char* begin = token.data();
  const char* end = begin + token.size();
  auto result = std::from_chars(begin, end, value);
  return !token.empty() && result.ec == std::errc() && result.ptr == end;
}

std::vector<std::string> SplitWhitespace(const std::string& line)
{
  std::istringstream in(line);
  return { std::istream_iterator<std::string>(in), std::istream_iterator<std::string>() };
}

// Splits text into lines (LF, CRLF or CR), numbered from 1.
std::vector<std::string> Lines(const std::string& text)
{
  std::vector<std::string> lines;
  std::string current;
  for (std::size_t i = 0; i < text.size(); ++i)
  {
    const char c = text[i];
    if (c == '\n' || c == '\r')
    {
      lines.push_back(current);
      current.clear();
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n')
      {
        ++i;
      }
    }
    else
    {
      current += c;
    }
  }
  if (!current.empty())
  {
    lines.push_back(current);
  }
  return lines;
}

void AppendUTF8(std::string& out, unsigned long cp)
{
  if (cp < 0x80)
  {
    out += static_cast<char>(cp);
  }
  else if (cp < 0x800)
  {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
  else if (cp < 0x10000)
  {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
  else
  {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

std::string DecodeUTF16(const std::string& bytes, std::size_t offset, bool bigEndian,
  const std::string& source)
{
  std::string out;
  int line = 1;
  const std::size_t n = bytes.size();
  if ((n - offset) % 2 != 0)
  {
    throw SegmentFormatError(source, 0, "UTF-16 text with an odd number of bytes (truncated?)");
  }
  auto unit = [&](std::size_t i) -> unsigned {
    const auto b0 = static_cast<unsigned char>(bytes[i]);
    const auto b1 = static_cast<unsigned char>(bytes[i + 1]);
    return bigEndian ? (b0 << 8 | b1) : (b1 << 8 | b0);
  };
  for (std::size_t i = offset; i + 1 < n; i += 2)
  {
    unsigned long cp = unit(i);
    if (cp >= 0xD800 && cp <= 0xDBFF)
    {
      if (i + 3 >= n || unit(i + 2) < 0xDC00 || unit(i + 2) > 0xDFFF)
      {
        throw SegmentFormatError(source, line, "invalid UTF-16 surrogate pair");
      }
      cp = 0x10000 + ((cp - 0xD800) << 10) + (unit(i + 2) - 0xDC00);
      i += 2;
    }
    else if (cp >= 0xDC00 && cp <= 0xDFFF)
    {
      throw SegmentFormatError(source, line, "invalid UTF-16 surrogate pair");
    }
    if (cp == '\n')
    {
      ++line;
    }
    AppendUTF8(out, cp);
  }
  return out;
}

void CheckUTF8(const std::string& text, const std::string& source)
{
  int line = 1;
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;)
  {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n')
    {
      ++line;
    }
    if (c == 0)
    {
      throw SegmentFormatError(source, line, "NUL byte in text (wrong encoding?)");
    }
    int extra = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : -1;
    if (extra < 0)
    {
      throw SegmentFormatError(source, line, "invalid UTF-8 byte (file is not UTF-8 or UTF-16)");
    }
    for (int k = 1; k <= extra; ++k)
    {
      if (i + k >= n || (static_cast<unsigned char>(text[i + k]) >> 6) != 0x2)
      {
        throw SegmentFormatError(source, line, "invalid UTF-8 byte (file is not UTF-8 or UTF-16)");
      }
    }
    i += extra + 1;
  }
}

// ---------------------------------------------------------------- TextGrid
// Praat's text serialization is a stream of numbers, "strings" (with "" for a
// quote) and <flags>; everything else (labels such as `xmin =`, indices in
// square brackets, `!` comments) only helps the human reader.
struct Token
{
  enum Kind
  {
    Number,
    String,
    Flag
  } Type;
  std::string Text;
  double Value = 0.0;
  int Line = 0;
};

std::vector<Token> TokenizePraat(const std::string& text, const std::string& source)
{
  std::vector<Token> tokens;
  int line = 1;
  const std::size_t n = text.size();
  std::size_t i = 0;
  auto isDigit = [](char c) { return c >= '0' && c <= '9'; };
  while (i < n)
  {
    const char c = text[i];
    if (c == '\n')
    {
      ++line;
      ++i;
    }
    else if (c == '!')
    {
      while (i < n && text[i] != '\n')
      {
        ++i;
      }
    }
    else if (c == '[')
    {
      while (i < n && text[i] != ']')
      {
        line += text[i] == '\n';
        ++i;
      }
      ++i;
    }
    else if (c == '"')
    {
      Token t{ Token::String, "", 0.0, line };
      ++i;
      for (;;)
      {
        if (i >= n)
        {
          throw SegmentFormatError(source, t.Line, "string not closed before the end of the file");
        }
        if (text[i] == '"')
        {
          if (i + 1 < n && text[i + 1] == '"')
          {
            t.Text += '"';
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        line += text[i] == '\n';
        t.Text += text[i++];
      }
      tokens.push_back(t);
    }
    else if (c == '<')
    {
      const std::size_t close = text.find('>', i);
      if (close == std::string::npos)
      {
        throw SegmentFormatError(source, line, "flag '<' not closed");
      }
      tokens.push_back({ Token::Flag, text.substr(i + 1, close - i - 1), 0.0, line });
      i = close + 1;
    }
    else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_')
    {
      while (i < n && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_'))
      {
        ++i;
      }
    }
    else if (isDigit(c) || ((c == '-' || c == '+' || c == '.') && i + 1 < n &&
                             (isDigit(text[i + 1]) || text[i + 1] == '.')))
    {
      std::size_t j = i;
      while (j < n && !std::isspace(static_cast<unsigned char>(text[j])) && text[j] != '"' &&
        text[j] != '!')
      {
        ++j;
      }
      Token t{ Token::Number, text.substr(i, j - i), 0.0, line };
      if (!ParseNumber(t.Text, t.Value))
      {
        throw SegmentFormatError(source, line, "'" + t.Text + "' is not a number");
      }
      tokens.push_back(t);
      i = j;
    }
    else
    {
      ++i;
    }
  }
  return tokens;
}

class TokenStream
{
public:
  TokenStream(std::vector<Token> tokens, const std::string& source, int lastLine)
    : Tokens(std::move(tokens))
    , Source(source)
    , LastLine(lastLine)
  {
  }

  const Token& Next(Token::Kind kind, const char* what)
  {
    if (this->Position >= this->Tokens.size())
    {
      throw SegmentFormatError(this->Source, this->LastLine,
        std::string("file ends where ") + what + " was expected (truncated?)");
    }
    const Token& t = this->Tokens[this->Position++];
    if (t.Type != kind)
    {
      throw SegmentFormatError(this->Source, t.Line,
        std::string("expected ") + what + ", found " +
          (t.Type == Token::Number ? "number " + t.Text : "'" + t.Text + "'"));
    }
    return t;
  }
  double NextNumber(const char* what) { return this->Next(Token::Number, what).Value; }
  long long NextCount(const char* what)
  {
    const Token& t = this->Next(Token::Number, what);
    if (t.Value < 0 || t.Value != std::floor(t.Value) || t.Value > 1e8)
    {
      throw SegmentFormatError(this->Source, t.Line, std::string("bad ") + what + " " + t.Text);
    }
    return static_cast<long long>(t.Value);
  }
  bool AtEnd() const { return this->Position >= this->Tokens.size(); }
  /// The line of the next token (after the last when at the end).
  int NextLine() const { return this->AtEnd() ? this->LastLine : this->Tokens[this->Position].Line; }

private:
  std::vector<Token> Tokens;
  std::string Source;
  int LastLine;
  std::size_t Position = 0;
};

struct TextGridTier
{
  std::string Class;
  std::string Name;
  int Line = 0;
  std::vector<PhonemeSegment> Intervals;
};

std::vector<TextGridTier> ParseTextGrid(const std::string& text, const std::string& source)
{
  if (text.compare(0, 12, "ooBinaryFile") == 0)
  {
    throw SegmentFormatError(source, 1, "binary TextGrid: save it from Praat as a text file");
  }
  const int lastLine = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
  TokenStream in(TokenizePraat(text, source), source, lastLine);
  const Token& fileType = in.Next(Token::String, "File type = \"ooTextFile\"");
  if (fileType.Text.compare(0, 10, "ooTextFile") != 0)
  {
    throw SegmentFormatError(source, fileType.Line, "not a Praat text file ('" + fileType.Text + "')");
  }
  const Token& objectClass = in.Next(Token::String, "Object class = \"TextGrid\"");
  if (objectClass.Text.compare(0, 8, "TextGrid") != 0)
  {
    throw SegmentFormatError(source, objectClass.Line,
      "a Praat '" + objectClass.Text + "', not a TextGrid");
  }
  in.NextNumber("xmin");
  in.NextNumber("xmax");
  const Token& exists = in.Next(Token::Flag, "tiers? <exists>");
  std::vector<TextGridTier> tiers;
  if (exists.Text != "exists")
  {
    return tiers;
  }
  const long long size = in.NextCount("number of tiers");
  for (long long k = 0; k < size; ++k)
  {
    TextGridTier tier;
    const Token& cls = in.Next(Token::String, "tier class");
    tier.Class = cls.Text;
    tier.Line = cls.Line;
    tier.Name = in.Next(Token::String, "tier name").Text;
    in.NextNumber("tier xmin");
    in.NextNumber("tier xmax");
    const long long count = in.NextCount("number of intervals");
    const bool intervals = tier.Class == "IntervalTier";
    if (!intervals && tier.Class != "TextTier")
    {
      throw SegmentFormatError(source, cls.Line, "unknown tier class '" + tier.Class + "'");
    }
    for (long long j = 0; j < count; ++j)
    {
      PhonemeSegment s;
      const Token& first = in.Next(Token::Number, intervals ? "interval xmin" : "point time");
      s.Line = first.Line;
      s.Start = first.Value;
      s.End = intervals ? in.NextNumber("interval xmax") : first.Value;
      s.Label = in.Next(Token::String, intervals ? "interval text" : "point mark").Text;
      tier.Intervals.push_back(s);
    }
    tiers.push_back(std::move(tier));
  }
  // A declared size smaller than what follows would silently cut the tier.
  if (!in.AtEnd())
  {
    throw SegmentFormatError(source, in.NextLine(),
      "more than the TextGrid declares: its tiers' sizes (" + std::to_string(size) +
        " tiers) end before this line; a size is wrong or the file is not one TextGrid");
  }
  return tiers;
}

const TextGridTier& ChooseTier(
  const std::vector<TextGridTier>& tiers, const std::string& name, const std::string& source)
{
  std::string names;
  for (const auto& t : tiers)
  {
    if (t.Class != "IntervalTier")
    {
      continue;
    }
    names += (names.empty() ? "" : ", ") + ("'" + t.Name + "'");
    if (!name.empty() && t.Name == name)
    {
      return t;
    }
  }
  if (name.empty())
  {
    for (const auto& t : tiers)
    {
      if (t.Class == "IntervalTier" && Lower(t.Name).find("phone") != std::string::npos)
      {
        return t;
      }
    }
    for (const auto& t : tiers)
    {
      if (t.Class == "IntervalTier")
      {
        return t;
      }
    }
    throw SegmentFormatError(source, 0, "TextGrid has no interval tier");
  }
  throw SegmentFormatError(
    source, 0, "TextGrid has no interval tier '" + name + "' (it has " + names + ")");
}

std::string QuotePraat(const std::string& s)
{
  std::string out = "\"";
  for (char c : s)
  {
    out += c;
    if (c == '"')
    {
      out += '"';
    }
  }
  return out + "\"";
}

std::string EncodeUTF16BE(const std::string& utf8)
{
  std::string out = "\xFE\xFF";
  auto put = [&out](unsigned u) {
    out += static_cast<char>(u >> 8);
    out += static_cast<char>(u & 0xFF);
  };
  for (std::size_t i = 0; i < utf8.size();)
  {
    const auto c = static_cast<unsigned char>(utf8[i]);
    unsigned long cp;
    int extra = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : 3;
    cp = extra == 0 ? c : extra == 1 ? (c & 0x1F) : extra == 2 ? (c & 0x0F) : (c & 0x07);
    for (int k = 1; k <= extra && i + k < utf8.size(); ++k)
    {
      cp = (cp << 6) | (static_cast<unsigned char>(utf8[i + k]) & 0x3F);
    }
    i += extra + 1;
    if (cp >= 0x10000)
    {
      cp -= 0x10000;
      put(0xD800 + static_cast<unsigned>(cp >> 10));
      put(0xDC00 + static_cast<unsigned>(cp & 0x3FF));
    }
    else
    {
      put(static_cast<unsigned>(cp));
    }
  }
  return out;
}

// Segments with the gaps between them filled by `filler` segments from `from`.
std::vector<PhonemeSegment> Tiled(
  const std::vector<PhonemeSegment>& segments, double from, const std::string& filler)
{
  std::vector<PhonemeSegment> out;
  double t = from;
  for (const auto& s : segments)
  {
    if (s.Start > t)
    {
      PhonemeSegment gap;
      gap.Start = t;
      gap.End = s.Start;
      gap.Label = filler;
      out.push_back(gap);
    }
    out.push_back(s);
    t = std::max(t, s.End);
  }
  return out;
}

std::string FormatTextGrid(const std::vector<PhonemeSegment>& segments, const SegmentWriteOptions& o)
{
  const double xmin = std::min(0.0, segments.empty() ? 0.0 : segments.front().Start);
  const double xmax = segments.empty() ? 0.0 : segments.back().End;
  const auto tiled = Tiled(segments, xmin, "");
  const std::string lo = FormatDouble(xmin), hi = FormatDouble(xmax);
  std::ostringstream out;
  out << "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\n";
  if (o.ShortTextGrid)
  {
    out << lo << "\n" << hi << "\n<exists>\n1\n\"IntervalTier\"\n" << QuotePraat(o.TierName) << "\n"
        << lo << "\n" << hi << "\n" << tiled.size() << "\n";
    for (const auto& s : tiled)
    {
      out << FormatDouble(s.Start) << "\n" << FormatDouble(s.End) << "\n" << QuotePraat(s.Label) << "\n";
    }
  }
  else
  {
    out << "xmin = " << lo << " \nxmax = " << hi << " \ntiers? <exists> \nsize = 1 \nitem []: \n"
        << "    item [1]:\n        class = \"IntervalTier\" \n        name = " << QuotePraat(o.TierName)
        << " \n        xmin = " << lo << " \n        xmax = " << hi
        << " \n        intervals: size = " << tiled.size() << " \n";
    for (std::size_t i = 0; i < tiled.size(); ++i)
    {
      out << "        intervals [" << i + 1 << "]:\n            xmin = " << FormatDouble(tiled[i].Start)
          << " \n            xmax = " << FormatDouble(tiled[i].End)
          << " \n            text = " << QuotePraat(tiled[i].Label) << " \n";
    }
  }
  return o.UTF16 ? EncodeUTF16BE(out.str()) : out.str();
}

// ---------------------------------------------------------------- line formats

namespace
{
// A segment's confidence column: a number from 0 to 1.
void ParseConfidence(const std::string& field, PhonemeSegment& s, const std::string& source, int lineNumber)
{
  if (!ParseNumber(field, s.Confidence))
  {
    throw SegmentFormatError(source, lineNumber, "confidence '" + field + "' is not a number");
  }
  if (!(s.Confidence >= 0.0 && s.Confidence <= 1.0))
  {
    throw SegmentFormatError(source, lineNumber, "confidence " + field + " is not between 0 and 1");
  }
}
} // namespace

std::vector<PhonemeSegment> ParseTSV(const std::string& text, const std::string& source)
{
  std::vector<PhonemeSegment> segments;
  const auto lines = Lines(text);
  bool first = true;
  for (std::size_t k = 0; k < lines.size(); ++k)
  {
    const std::string& line = lines[k];
    const int lineNumber = static_cast<int>(k) + 1;
    if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#')
    {
      continue;
    }
    std::vector<std::string> fields;
    if (line.find('\t') != std::string::npos)
    {
      std::size_t b = 0;
      for (;;)
      {
        const std::size_t tab = line.find('\t', b);
        fields.push_back(line.substr(b, tab == std::string::npos ? std::string::npos : tab - b));
        if (tab == std::string::npos)
        {
          break;
        }
        b = tab + 1;
      }
    }
    else
    {
      fields = SplitWhitespace(line);
    }
    PhonemeSegment s;
    s.Line = lineNumber;
    if (fields.size() < 2 || !ParseNumber(fields[0], s.Start))
    {
      if (first && !fields.empty() && Lower(fields[0]) == "start")
      {
        first = false;
        continue; // header row
      }
      throw SegmentFormatError(source, lineNumber, "expected 'start end phoneme', found '" + line + "'");
    }
    first = false;
    if (!ParseNumber(fields[1], s.End))
    {
      throw SegmentFormatError(source, lineNumber, "end time '" + fields[1] + "' is not a number");
    }
    if (fields.size() < 3)
    {
      throw SegmentFormatError(source, lineNumber, "no phoneme after the times (truncated?)");
    }
    s.Label = fields[2];
    if (fields.size() > 3 && !fields[3].empty())
    {
      ParseConfidence(fields[3], s, source, lineNumber);
    }
    segments.push_back(s);
  }
  return segments;
}

std::vector<PhonemeSegment> ParseCTM(const std::string& text, const std::string& source)
{
  std::vector<PhonemeSegment> segments;
  const auto lines = Lines(text);
  for (std::size_t k = 0; k < lines.size(); ++k)
  {
    const int lineNumber = static_cast<int>(k) + 1;
    const auto f = SplitWhitespace(lines[k]);
    if (f.empty() || f[0].compare(0, 2, ";;") == 0)
    {
      continue;
    }
    PhonemeSegment s;
    s.Line = lineNumber;
    double duration = 0.0;
    if (f.size() < 5)
    {
      throw SegmentFormatError(source, lineNumber,
        "expected 'utterance channel start duration label', found " + std::to_string(f.size()) +
          " fields (truncated?)");
    }
    if (!ParseNumber(f[2], s.Start) || !ParseNumber(f[3], duration))
    {
      throw SegmentFormatError(source, lineNumber, "start or duration is not a number");
    }
    if (duration < 0)
    {
      throw SegmentFormatError(source, lineNumber, "negative duration " + f[3]);
    }
    s.End = s.Start + duration;
    s.Label = f[4];
    if (f.size() > 5)
    {
      ParseConfidence(f[5], s, source, lineNumber);
    }
    segments.push_back(s);
  }
  return segments;
}

std::vector<PhonemeSegment> ParseHTK(const std::string& text, const std::string& source)
{
  std::vector<PhonemeSegment> segments;
  const auto lines = Lines(text);
  for (std::size_t k = 0; k < lines.size(); ++k)
  {
    const int lineNumber = static_cast<int>(k) + 1;
    const auto f = SplitWhitespace(lines[k]);
    if (f.empty() || f[0] == "///")
    {
      continue;
    }
    long long a = 0, b = 0;
    if (f.size() < 3)
    {
      throw SegmentFormatError(source, lineNumber, "expected 'start end label' (truncated?)");
    }
    if (!ParseInteger(f[0], a) || !ParseInteger(f[1], b))
    {
      throw SegmentFormatError(source, lineNumber, "HTK times must be integers in 100 ns units");
    }
    PhonemeSegment s;
    s.Line = lineNumber;
    s.Start = static_cast<double>(a) * 1e-7;
    s.End = static_cast<double>(b) * 1e-7;
    s.Label = f[2];
    segments.push_back(s);
  }
  return segments;
}

std::vector<PhonemeSegment> ParseFestival(const std::string& text, const std::string& source)
{
  std::vector<PhonemeSegment> segments;
  const auto lines = Lines(text);
  std::size_t k = 0;
  // Header up to the '#' line (separator, nfields, ...), when there is one.
  for (std::size_t j = 0; j < lines.size(); ++j)
  {
    if (lines[j].find_first_not_of(" \t") != std::string::npos &&
      lines[j].substr(lines[j].find_first_not_of(" \t")) == "#")
    {
      k = j + 1;
      break;
    }
  }
  double previous = 0.0;
  for (; k < lines.size(); ++k)
  {
    const int lineNumber = static_cast<int>(k) + 1;
    const auto f = SplitWhitespace(lines[k]);
    if (f.empty())
    {
      continue;
    }
    PhonemeSegment s;
    s.Line = lineNumber;
    if (f.size() < 3)
    {
      throw SegmentFormatError(source, lineNumber, "expected 'end colour label' (truncated?)");
    }
    if (!ParseNumber(f[0], s.End))
    {
      throw SegmentFormatError(source, lineNumber, "end time '" + f[0] + "' is not a number");
    }
    s.Start = previous;
    s.Label = f[2];
    previous = s.End;
    segments.push_back(s);
  }
  return segments;
}

std::vector<PhonemeSegment> ParseSphinx(
  const std::string& text, const std::string& source, double frameShift)
{
  std::vector<PhonemeSegment> segments;
  const auto lines = Lines(text);
  for (std::size_t k = 0; k < lines.size(); ++k)
  {
    const int lineNumber = static_cast<int>(k) + 1;
    const auto f = SplitWhitespace(lines[k]);
    if (f.empty())
    {
      continue;
    }
    PhonemeSegment s;
    s.Line = lineNumber;
    if (f.size() < 3)
    {
      throw SegmentFormatError(source, lineNumber, "expected 'label start end [posterior]' (truncated?)");
    }
    if (!ParseNumber(f[1], s.Start) || !ParseNumber(f[2], s.End))
    {
      throw SegmentFormatError(source, lineNumber, "start or end is not a number");
    }
    s.End += frameShift;
    s.Label = f[0];
    const std::size_t paren = s.Label.find('(');
    if (paren != std::string::npos && paren > 0 && s.Label.back() == ')')
    {
      s.Label.erase(paren);
    }
    if (f.size() > 3 && !ParseNumber(f[3], s.Confidence))
    {
      throw SegmentFormatError(source, lineNumber, "posterior '" + f[3] + "' is not a number");
    }
    if (f.size() > 3 && !(s.Confidence >= 0.0 && s.Confidence <= 1.0))
    {
      throw SegmentFormatError(source, lineNumber, "posterior " + f[3] + " is not between 0 and 1");
    }
    segments.push_back(s);
  }
  return segments;
}
} // namespace

SegmentFormatError::SegmentFormatError(const std::string& source, int line, const std::string& reason)
  : std::runtime_error(Where(source, line) + ": " + reason)
  , Source(source)
  , Line(line)
  , Reason(reason)
{
}

const char* SegmentFormatName(SegmentFormat format)
{
  switch (format)
  {
    case SegmentFormat::TSV:
      return "tsv";
    case SegmentFormat::TextGrid:
      return "textgrid";
    case SegmentFormat::CTM:
      return "ctm";
    case SegmentFormat::HTKLab:
      return "htk";
    case SegmentFormat::FestivalLab:
      return "festival";
    case SegmentFormat::Sphinx:
      return "sphinx";
    default:
      return "unknown";
  }
}

SegmentFormat SegmentFormatFromName(const std::string& name)
{
  const std::string n = Lower(name);
  for (auto f : { SegmentFormat::TSV, SegmentFormat::TextGrid, SegmentFormat::CTM,
         SegmentFormat::HTKLab, SegmentFormat::FestivalLab, SegmentFormat::Sphinx })
  {
    if (n == SegmentFormatName(f))
    {
      return f;
    }
  }
  return SegmentFormat::Unknown;
}

std::string DecodeText(const std::string& bytes, const std::string& source)
{
  const auto b = [&bytes](std::size_t i) {
    return i < bytes.size() ? static_cast<unsigned char>(bytes[i]) : 0x100u;
  };
  if (b(0) == 0xFE && b(1) == 0xFF)
  {
    return DecodeUTF16(bytes, 2, true, source);
  }
  if (b(0) == 0xFF && b(1) == 0xFE)
  {
    return DecodeUTF16(bytes, 2, false, source);
  }
  std::string text = bytes;
  if (b(0) == 0xEF && b(1) == 0xBB && b(2) == 0xBF)
  {
    text = bytes.substr(3);
  }
  else if (bytes.size() >= 4 && bytes.size() % 2 == 0 && b(0) == 0 && b(1) != 0 && b(2) == 0)
  {
    return DecodeUTF16(bytes, 0, true, source);
  }
  else if (bytes.size() >= 4 && bytes.size() % 2 == 0 && b(0) != 0 && b(1) == 0 && b(3) == 0)
  {
    return DecodeUTF16(bytes, 0, false, source);
  }
  CheckUTF8(text, source);
  return text;
}

std::string ReadFileBytes(const std::string& fileName)
{
  std::ifstream in(fileName, std::ios::binary);
  if (!in)
  {
    throw SegmentFormatError(fileName, 0, "cannot open the file");
  }
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

SegmentFormat GuessSegmentFormat(const std::string& fileName, const std::string& text)
{
  const std::string name = Lower(fileName);
  if (EndsWith(name, ".textgrid"))
  {
    return SegmentFormat::TextGrid;
  }
  if (EndsWith(name, ".ctm"))
  {
    return SegmentFormat::CTM;
  }
  if (EndsWith(name, ".tsv"))
  {
    return SegmentFormat::TSV;
  }
  if (EndsWith(name, ".seg") || EndsWith(name, ".sphinx") || EndsWith(name, ".ps"))
  {
    return SegmentFormat::Sphinx;
  }
  const auto lines = Lines(text);
  if (text.find("ooTextFile") != std::string::npos)
  {
    return SegmentFormat::TextGrid;
  }
  bool festivalHeader = false;
  for (const auto& l : lines)
  {
    festivalHeader = festivalHeader || l == "#";
  }
  if (EndsWith(name, ".lab"))
  {
    return festivalHeader ? SegmentFormat::FestivalLab : SegmentFormat::HTKLab;
  }
  if (festivalHeader)
  {
    return SegmentFormat::FestivalLab;
  }
  // First data line decides: label first -> Sphinx, integers -> HTK, 5+ fields -> CTM.
  for (const auto& l : lines)
  {
    const auto f = SplitWhitespace(l);
    if (f.empty() || l[0] == '#' || f[0].compare(0, 2, ";;") == 0)
    {
      continue;
    }
    double x;
    long long i;
    if (f.size() >= 5 && ParseNumber(f[2], x) && ParseNumber(f[3], x))
    {
      return SegmentFormat::CTM;
    }
    if (f.size() >= 3 && !ParseNumber(f[0], x) && ParseNumber(f[1], x) && ParseNumber(f[2], x))
    {
      return SegmentFormat::Sphinx;
    }
    if (f.size() >= 3 && ParseInteger(f[0], i) && ParseInteger(f[1], i) && i > 100000)
    {
      return SegmentFormat::HTKLab;
    }
    return SegmentFormat::TSV;
  }
  return SegmentFormat::TSV;
}

std::vector<std::string> ListTextGridTiers(const std::string& text, const std::string& source)
{
  std::vector<std::string> names;
  for (const auto& t : ParseTextGrid(text, source))
  {
    if (t.Class == "IntervalTier")
    {
      names.push_back(t.Name);
    }
  }
  return names;
}

std::vector<PhonemeSegment> ParseSegments(const std::string& text, SegmentFormat format,
  const std::string& source, const SegmentReadOptions& options)
{
  std::vector<PhonemeSegment> segments;
  switch (format)
  {
    case SegmentFormat::TSV:
      segments = ParseTSV(text, source);
      break;
    case SegmentFormat::TextGrid:
    {
      const auto tiers = ParseTextGrid(text, source);
      segments = ChooseTier(tiers, options.TierName, source).Intervals;
      break;
    }
    case SegmentFormat::CTM:
      segments = ParseCTM(text, source);
      break;
    case SegmentFormat::HTKLab:
      segments = ParseHTK(text, source);
      break;
    case SegmentFormat::FestivalLab:
      segments = ParseFestival(text, source);
      break;
    case SegmentFormat::Sphinx:
      segments = ParseSphinx(text, source, options.FrameShift);
      break;
    default:
      throw SegmentFormatError(source, 0, "unknown segment format");
  }
  ValidateSegments(segments, source);
  // Within the validation's 1 ns tolerance (a CTM's start + duration rounds
  // so), times are snapped: no segment starts before 0 or before the one
  // before it ends, none ends before it starts.
  for (std::size_t k = 0; k < segments.size(); ++k)
  {
    auto& s = segments[k];
    s.Start = std::max(s.Start, k > 0 ? segments[k - 1].End : 0.0);
    s.End = std::max(s.End, s.Start);
  }
  return segments;
}

void ValidateSegments(const std::vector<PhonemeSegment>& segments, const std::string& source)
{
  constexpr double tolerance = 1e-9; // 1 ns: far below any format's resolution
  for (std::size_t i = 0; i < segments.size(); ++i)
  {
    const auto& s = segments[i];
    if (!std::isfinite(s.Start) || !std::isfinite(s.End))
    {
      throw SegmentFormatError(source, s.Line, "segment time is not a finite number");
    }
    if (s.Start < -tolerance)
    {
      throw SegmentFormatError(source, s.Line, "negative start time " + FormatDouble(s.Start));
    }
    if (s.End < s.Start - tolerance)
    {
      throw SegmentFormatError(source, s.Line,
        "segment ends (" + FormatDouble(s.End) + ") before it starts (" + FormatDouble(s.Start) + ")");
    }
    if (i > 0 && s.Start < segments[i - 1].End - tolerance)
    {
      throw SegmentFormatError(source, s.Line,
        "segment starting at " + FormatDouble(s.Start) + " overlaps the one before it (ends at " +
          FormatDouble(segments[i - 1].End) + ")");
    }
  }
}

void NormalizePhonemeLabels(std::vector<PhonemeSegment>& segments, const std::string& source, bool keepUnknown)
{
  for (auto& s : segments)
  {
    const std::string symbol = vtkPhonemeInventory::Normalize(s.Label);
    if (symbol.empty() && !keepUnknown)
    {
      throw SegmentFormatError(source, s.Line, "unknown phoneme '" + s.Label + "'");
    }
    s.Label = symbol.empty() ? s.Label : symbol;
  }
}

std::vector<PhonemeSegment> ReadSegmentFile(
  const std::string& fileName, SegmentFormat format, const SegmentReadOptions& options, SegmentFormat* detected)
{
  const std::string text = DecodeText(ReadFileBytes(fileName), fileName);
  if (format == SegmentFormat::Unknown)
  {
    format = GuessSegmentFormat(fileName, text);
  }
  if (detected)
  {
    *detected = format;
  }
  return ParseSegments(text, format, fileName, options);
}

void CheckSegmentsWithin(
  const std::vector<PhonemeSegment>& segments, double begin, double end, const std::string& source, double tolerance)
{
  if (segments.empty())
  {
    throw std::runtime_error(source + ": holds no segment");
  }
  for (std::size_t i = 0; i < segments.size(); ++i)
  {
    const PhonemeSegment& s = segments[i];
    if (s.Start < begin - tolerance || s.End > end + tolerance)
    {
      throw std::runtime_error(source + ": segment " + std::to_string(i + 1) + " (" + s.Label + ", " + FormatDouble(s.Start) +
        "-" + FormatDouble(s.End) + " s) lies outside the recording (" + FormatDouble(begin) + "-" + FormatDouble(end) +
        " s): segments of another recording, or in another time unit?");
    }
  }
}

std::string FormatSegments(
  const std::vector<PhonemeSegment>& segments, SegmentFormat format, const SegmentWriteOptions& o)
{
  // The line formats hold one segment a line: a label with a line break or a
  // tab (a TextGrid's may) would break the file.
  if (format != SegmentFormat::TextGrid)
  {
    for (std::size_t i = 0; i < segments.size(); ++i)
    {
      if (segments[i].Label.find_first_of("\n\r\t") != std::string::npos)
      {
        throw std::runtime_error("the label of segment " + std::to_string(i + 1) + " holds a line break or a tab, which " +
          SegmentFormatName(format) + " cannot hold (write a TextGrid)");
      }
    }
  }
  std::ostringstream out;
  switch (format)
  {
    case SegmentFormat::TSV:
    {
      bool confidence = false;
      for (const auto& s : segments)
      {
        confidence = confidence || s.Confidence >= 0;
      }
      out << "start\tend\tphoneme" << (confidence ? "\tconfidence" : "") << "\n";
      for (const auto& s : segments)
      {
        out << FormatDouble(s.Start) << "\t" << FormatDouble(s.End) << "\t" << s.Label;
        if (confidence)
        {
          out << "\t" << (s.Confidence >= 0 ? FormatDouble(s.Confidence) : "");
        }
        out << "\n";
      }
      return out.str();
    }
    case SegmentFormat::TextGrid:
      return FormatTextGrid(segments, o);
    case SegmentFormat::CTM:
      for (const auto& s : segments)
      {
        out << o.Utterance << " " << o.Channel << " " << FormatDouble(s.Start) << " "
            << FormatDouble(s.End - s.Start) << " " << s.Label;
        if (s.Confidence >= 0)
        {
          out << " " << FormatDouble(s.Confidence);
        }
        out << "\n";
      }
      return out.str();
    case SegmentFormat::HTKLab:
      for (const auto& s : segments)
      {
        out << std::llround(s.Start * 1e7) << " " << std::llround(s.End * 1e7) << " " << s.Label << "\n";
      }
      return out.str();
    case SegmentFormat::FestivalLab:
      out << "separator ;\nnfields 1\n#\n";
      for (const auto& s : Tiled(segments, 0.0, SilenceName))
      {
        out << FormatDouble(s.End) << " 125 " << s.Label << "\n";
      }
      return out.str();
    case SegmentFormat::Sphinx:
      for (const auto& s : segments)
      {
        char line[64];
        std::snprintf(line, sizeof(line), " %.3f %.3f %.6f\n", s.Start, s.End - o.FrameShift,
          s.Confidence >= 0 ? s.Confidence : 1.0);
        out << s.Label << line;
      }
      return out.str();
    default:
      throw SegmentFormatError("", 0, "unknown segment format");
  }
}

std::vector<PhonemeSegment> PlaceSegments(
  const std::vector<PhonemeSegment>& segments, double offset, double total)
{
  std::vector<PhonemeSegment> placed;
  auto append = [&placed](double start, double end, const std::string& label, double confidence) {
    if (end <= start)
    {
      return;
    }
    if (!placed.empty() && label == SilenceName && placed.back().Label == SilenceName)
    {
      placed.back().End = end;
      return;
    }
    PhonemeSegment s;
    s.Start = start;
    s.End = end;
    s.Label = label;
    s.Confidence = confidence;
    placed.push_back(s);
  };
  double cursor = 0.0;
  for (const auto& s : segments)
  {
    const double start = std::max(cursor, s.Start + offset), end = std::min(total, s.End + offset);
    append(cursor, start, SilenceName, -1.0);
    append(start, end, s.Label, s.Confidence);
    cursor = std::max(cursor, end);
  }
  append(cursor, total, SilenceName, -1.0);
  return placed;
}

std::string FormatDouble(double value)
{
  char buffer[64];
  auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}
} // namespace articulate
