#include "ArticulateProvenance.h"

#include "ArticulateAtomicFile.h"
#include "ArticulateCollectionFile.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <filesystem>
#include <stdexcept>

namespace articulate
{
const char* const ProvenanceFileName = "provenance.json";

namespace
{
// FNV-1a, 64 bits: fast, and enough to tell a changed scan from the same one.
constexpr std::uint64_t FNVOffset = 1469598103934665603ULL;
constexpr std::uint64_t FNVPrime = 1099511628211ULL;

std::uint64_t HashFile(const std::string& path)
{
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f)
  {
    throw std::runtime_error(path + ": cannot read it to record what an output is made from");
  }
  std::uint64_t hash = FNVOffset;
  std::vector<unsigned char> buffer(1 << 20);
  std::size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), f)) > 0)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      hash = (hash ^ buffer[i]) * FNVPrime;
    }
  }
  std::fclose(f);
  return hash;
}

// Size and time of a file; false when it is not there.
bool Stat(const std::string& path, std::uint64_t& size, long long& modified)
{
  std::error_code error;
  const auto s = std::filesystem::file_size(path, error);
  if (error)
  {
    return false;
  }
  const auto t = std::filesystem::last_write_time(path, error);
  if (error)
  {
    return false;
  }
  size = s;
  modified = std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count();
  return true;
}

// Hashes as text: JSON numbers are doubles, which cannot hold 64 bits.
std::string HashText(std::uint64_t hash)
{
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(hash));
  return text;
}
} // namespace

ProvenanceInput RecordInput(const std::string& corpus, const std::string& file)
{
  ProvenanceInput input;
  input.File = file;
  const std::string path = corpus + "/" + file;
  if (!Stat(path, input.Size, input.Modified))
  {
    throw std::runtime_error(path + ": missing, although an output is being made from it");
  }
  input.Hash = HashFile(path);
  return input;
}

std::vector<ProvenanceInput> RecordCollection(const std::string& corpus, const std::string& collection)
{
  std::vector<ProvenanceInput> inputs{ RecordInput(corpus, collection) };
  const std::string folder = FolderOfFile(collection);
  for (const CollectionEntry& entry : ReadCollection(corpus + "/" + collection))
  {
    inputs.push_back(RecordInput(corpus, (folder == "." ? "" : folder + "/") + entry.File));
  }
  return inputs;
}

void WriteProvenance(const std::string& folder, const Provenance& provenance, const std::string& fileName)
{
  json::Value j = { { "format", "articulate-provenance" }, { "stage", provenance.Stage },
    { "settings", provenance.Settings }, { "inputs", json::Value::array() } };
  for (const auto& input : provenance.Inputs)
  {
    j["inputs"].push_back({ { "file", input.File }, { "size", input.Size }, { "modified_ns", input.Modified },
      { "fnv1a64", HashText(input.Hash) } });
  }
  json::WriteFile(folder + "/" + fileName, j);
}

bool ReadProvenance(const std::string& folder, Provenance& provenance, const std::string& fileName)
{
  const std::string file = folder + "/" + fileName;
  if (!std::filesystem::exists(file))
  {
    return false;
  }
  const json::Value j = json::ReadFile(file);
  const json::Object top(j, file, "");
  if (top.String("format") != "articulate-provenance")
  {
    top.Fail("format", "must be \"articulate-provenance\"");
  }
  provenance = Provenance();
  provenance.Stage = top.String("stage");
  if (top.Has("settings"))
  {
    provenance.Settings = top.Child("settings").Get();
  }
  for (const json::Object& e : top.Children("inputs"))
  {
    ProvenanceInput input;
    input.File = e.String("file");
    input.Size = static_cast<std::uint64_t>(e.Integer("size", 0));
    input.Modified = e.Integer("modified_ns", std::numeric_limits<long long>::min());
    const std::string hash = e.String("fnv1a64");
    char* end = nullptr;
    input.Hash = std::strtoull(hash.c_str(), &end, 16);
    if (hash.size() != 16 || !end || *end)
    {
      e.Fail("fnv1a64", "must be 16 hexadecimal digits");
    }
    provenance.Inputs.push_back(input);
  }
  return true;
}

void CheckInputsUnchanged(const std::string& corpus, const Provenance& provenance, const std::string& output)
{
  const std::string rerun = "run articulate " + provenance.Stage + " " + corpus + " again";
  for (const auto& input : provenance.Inputs)
  {
    const std::string path = corpus + "/" + input.File;
    std::uint64_t size = 0;
    long long modified = 0;
    if (!Stat(path, size, modified))
    {
      throw std::runtime_error(output + ": made by articulate " + provenance.Stage + " from " + input.File +
        ", which is gone: " + rerun);
    }
    if (size == input.Size && modified == input.Modified)
    {
      continue;
    }
    if (size != input.Size || HashFile(path) != input.Hash)
    {
      throw std::runtime_error(output + ": made by articulate " + provenance.Stage + " from " + input.File +
        ", which has changed since (" + std::to_string(input.Size) + " bytes then, " + std::to_string(size) +
        " now): " + rerun);
    }
  }
}
} // namespace articulate
