#include "ArticulateJSON.h"

#include "ArticulateAtomicFile.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>

namespace articulate
{
namespace json
{
Value ReadFile(const std::string& fileName)
{
  std::ifstream in(fileName, std::ios::binary);
  if (!in)
  {
    throw std::runtime_error(fileName + ": cannot open the file");
  }
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // None of the toolkit's files nests deeper than a few levels; a file nested
  // thousands deep is refused before the parser and the value's destructor
  // recurse through it (150,000 levels overflowed the stack).
  int depth = 0;
  bool inString = false;
  long line = 1;
  for (std::size_t i = 0; i < text.size(); ++i)
  {
    const char c = text[i];
    line += c == '\n';
    if (inString)
    {
      i += c == '\\';
      inString = c != '"';
    }
    else if (c == '"')
    {
      inString = true;
    }
    else if ((c == '[' || c == '{') && ++depth > MaximumDepth)
    {
      throw std::runtime_error(fileName + ":" + std::to_string(line) + ": invalid JSON (nested deeper than " +
        std::to_string(MaximumDepth) + " levels)");
    }
    else if (c == ']' || c == '}')
    {
      --depth;
    }
  }
  try
  {
    return Value::parse(text);
  }
  catch (const nlohmann::json::parse_error& e)
  {
    const std::size_t at = std::min<std::size_t>(e.byte, text.size());
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
    std::string reason = e.what();
    const std::size_t colon = reason.find(": ", reason.find("parse error"));
    if (colon != std::string::npos)
    {
      reason = reason.substr(colon + 2);
    }
    throw std::runtime_error(fileName + ":" + std::to_string(line) + ": invalid JSON (" + reason + ")");
  }
  catch (const nlohmann::json::exception& e)
  {
    // A number beyond a double's range (out_of_range.406) is not a parse
    // error to nlohmann, and says no position.
    std::string reason = e.what();
    const std::size_t bracket = reason.find("] ");
    if (bracket != std::string::npos)
    {
      reason = reason.substr(bracket + 2);
    }
    constexpr std::size_t longest = 80;
    if (reason.size() > longest)
    {
      reason = reason.substr(0, longest) + "...";
    }
    throw std::runtime_error(fileName + ": invalid JSON (" + reason + ")");
  }
}

void WriteFile(const std::string& fileName, const Value& value)
{
  WriteFileAtomically(fileName, value.dump(2) + "\n");
}

Object::Object(const Value& value, std::string source, std::string path)
  : Data(&value)
  , Source(std::move(source))
  , Path(std::move(path))
{
  if (!value.is_object())
  {
    throw std::runtime_error(
      this->Source + ": " + (this->Path.empty() ? std::string("the file") : this->Path) +
      " must be a JSON object");
  }
}

void Object::Fail(const std::string& key, const std::string& what) const
{
  throw std::runtime_error(
    this->Source + ": " + (this->Path.empty() ? "" : this->Path + ".") + key + " " + what);
}

bool Object::Has(const std::string& key) const
{
  return this->Data->contains(key);
}

const Value& Object::Member(const std::string& key) const
{
  auto it = this->Data->find(key);
  if (it == this->Data->end())
  {
    this->Fail(key, "is missing");
  }
  return *it;
}

double Object::Number(const std::string& key) const
{
  const Value& v = this->Member(key);
  if (!v.is_number() || !std::isfinite(v.get<double>()))
  {
    this->Fail(key, "must be a number");
  }
  return v.get<double>();
}

double Object::Number(const std::string& key, double fallback) const
{
  return this->Has(key) ? this->Number(key) : fallback;
}

long long Object::Integer(const std::string& key, long long minimum) const
{
  const Value& v = this->Member(key);
  if (!v.is_number_integer() || v.get<long long>() < minimum)
  {
    this->Fail(key, "must be an integer >= " + std::to_string(minimum));
  }
  return v.get<long long>();
}

long long Object::Integer(const std::string& key, long long minimum, long long fallback) const
{
  return this->Has(key) ? this->Integer(key, minimum) : fallback;
}

int Object::Bounded(const std::string& key, int minimum, int maximum) const
{
  const Value& v = this->Member(key);
  if (!v.is_number_integer() || (v.is_number_unsigned() && v.get<unsigned long long>() > static_cast<unsigned long long>(maximum)) ||
    v.get<long long>() < minimum || v.get<long long>() > maximum)
  {
    this->Fail(key, "must be an integer from " + std::to_string(minimum) + " to " + std::to_string(maximum));
  }
  return static_cast<int>(v.get<long long>());
}

std::string Object::String(const std::string& key) const
{
  const Value& v = this->Member(key);
  if (!v.is_string())
  {
    this->Fail(key, "must be a string");
  }
  return v.get<std::string>();
}

int Object::FormatVersion(const std::string& format, int newestVersion) const
{
  const std::string found = this->String("format");
  if (found != format)
  {
    this->Fail("format", "is '" + found + "', expected '" + format + "'");
  }
  const long long version = this->Integer("version", 1, 1);
  if (version > newestVersion)
  {
    this->Fail("version", "is newer than this reader (" + std::to_string(newestVersion) + ")");
  }
  return static_cast<int>(version);
}

std::string Object::String(const std::string& key, const std::string& fallback) const
{
  return this->Has(key) ? this->String(key) : fallback;
}

bool Object::Boolean(const std::string& key, bool fallback) const
{
  if (!this->Has(key))
  {
    return fallback;
  }
  const Value& v = this->Member(key);
  if (!v.is_boolean())
  {
    this->Fail(key, "must be true or false");
  }
  return v.get<bool>();
}

std::vector<double> Object::Numbers(const std::string& key, std::size_t count) const
{
  const Value& v = this->Member(key);
  if (!v.is_array() || v.size() != count ||
    !std::all_of(v.begin(), v.end(), [](const Value& x) { return x.is_number(); }))
  {
    this->Fail(key, "must be an array of " + std::to_string(count) + " numbers");
  }
  return v.get<std::vector<double>>();
}

Object Object::Child(const std::string& key) const
{
  return Object(this->Member(key), this->Source, (this->Path.empty() ? "" : this->Path + ".") + key);
}

std::vector<Object> Object::Children(const std::string& key) const
{
  const Value& v = this->Member(key);
  if (!v.is_array())
  {
    this->Fail(key, "must be an array");
  }
  std::vector<Object> children;
  for (std::size_t i = 0; i < v.size(); ++i)
  {
    children.emplace_back(v[i], this->Source,
      (this->Path.empty() ? "" : this->Path + ".") + key + "[" + std::to_string(i) + "]");
  }
  return children;
}

Value Object::Others(const std::vector<std::string>& known) const
{
  Value others = Value::object();
  for (auto it = this->Data->begin(); it != this->Data->end(); ++it)
  {
    if (std::find(known.begin(), known.end(), it.key()) == known.end())
    {
      others[it.key()] = it.value();
    }
  }
  return others;
}
} // namespace json
} // namespace articulate
