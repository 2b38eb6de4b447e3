#include "GLTFMorphAnimation.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace articulate
{
namespace gltf
{
namespace
{
// glTF 2.0 constants (specification, section 3.6 and 4.4).
constexpr std::uint32_t Magic = 0x46546C67;     // "glTF"
constexpr std::uint32_t Version = 2;
constexpr std::uint32_t JSONChunk = 0x4E4F534A; // "JSON"
constexpr std::uint32_t BINChunk = 0x004E4942;  // "BIN\0"
constexpr int UnsignedByte = 5121;
constexpr int UnsignedShort = 5123;
constexpr int UnsignedInt = 5125;
constexpr int Float = 5126;
constexpr int ArrayBuffer = 34962;
constexpr int ElementArrayBuffer = 34963;
constexpr int Triangles = 4;
// Largest index a 16-bit index accessor may hold (65,535 is the primitive-restart value).
constexpr std::size_t Largest16BitIndex = 65534;

/// The binary chunk under construction and the JSON describing it.
class BufferBuilder
{
public:
  explicit BufferBuilder(nlohmann::json& document)
    : Document(document)
  {
  }

  /// A new accessor over `count` elements of `type` (SCALAR, VEC3) in a view of its own.
  template <typename T>
  int Add(const std::vector<T>& values, int componentType, const char* type, int components, int target,
    bool bounds)
  {
    this->Pad();
    const std::size_t offset = this->Bytes.size();
    this->Bytes.resize(offset + values.size() * sizeof(T));
    if (!values.empty())
    {
      std::memcpy(&this->Bytes[offset], values.data(), values.size() * sizeof(T));
    }
    nlohmann::json view = { { "buffer", 0 }, { "byteOffset", offset }, { "byteLength", values.size() * sizeof(T) } };
    if (target)
    {
      view["target"] = target;
    }
    this->Document["bufferViews"].push_back(view);
    nlohmann::json accessor = { { "bufferView", this->Document["bufferViews"].size() - 1 },
      { "componentType", componentType }, { "count", values.size() / components }, { "type", type } };
    if (bounds)
    {
      std::vector<double> lo(components, std::numeric_limits<double>::infinity());
      std::vector<double> hi(components, -std::numeric_limits<double>::infinity());
      for (std::size_t i = 0; i < values.size(); ++i)
      {
        lo[i % components] = std::min(lo[i % components], static_cast<double>(values[i]));
        hi[i % components] = std::max(hi[i % components], static_cast<double>(values[i]));
      }
      accessor["min"] = lo;
      accessor["max"] = hi;
    }
    this->Document["accessors"].push_back(accessor);
    return static_cast<int>(this->Document["accessors"].size() - 1);
  }

  void Pad()
  {
    while (this->Bytes.size() % 4)
    {
      this->Bytes.push_back('\0');
    }
  }

  std::string Bytes;

private:
  nlohmann::json& Document;
};

void AppendWord(std::string& out, std::uint32_t word)
{
  char bytes[4];
  std::memcpy(bytes, &word, 4); // glTF is little-endian, as every machine we build for
  out.append(bytes, 4);
}

std::uint32_t ReadWord(const std::string& bytes, std::size_t at)
{
  std::uint32_t word = 0;
  std::memcpy(&word, bytes.data() + at, 4);
  return word;
}

void CheckSize(std::size_t size, std::size_t expected, const std::string& what)
{
  if (size != expected)
  {
    throw std::invalid_argument(
      what + " holds " + std::to_string(size) + " values where " + std::to_string(expected) + " were expected");
  }
}

/// Reads accessor `index` as doubles (normalized integers to [0, 1]), `components` per element.
std::vector<double> ReadAccessor(const nlohmann::json& document, const std::string& bin, int index, int components)
{
  const auto& accessors = document.at("accessors");
  if (index < 0 || index >= static_cast<int>(accessors.size()))
  {
    throw std::runtime_error("accessor " + std::to_string(index) + " does not exist");
  }
  const auto& accessor = accessors[index];
  if (accessor.contains("sparse"))
  {
    throw std::runtime_error("sparse accessors are not read");
  }
  const std::string type = accessor.at("type");
  const int expected = type == "SCALAR" ? 1 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 0;
  if (expected == 0 || (components != 0 && expected != components && !(components == 3 && expected == 4)))
  {
    throw std::runtime_error("accessor " + std::to_string(index) + " is " + type + ", not what it is used for");
  }
  const int componentType = accessor.at("componentType");
  const std::size_t size = componentType == Float || componentType == UnsignedInt ? 4
    : componentType == UnsignedShort                                            ? 2
    : componentType == UnsignedByte                                             ? 1
                                                                                : 0;
  if (size == 0)
  {
    throw std::runtime_error("accessor " + std::to_string(index) + " has component type " +
      std::to_string(componentType) + ", which is not read");
  }
  const bool normalized = accessor.value("normalized", false);
  const std::size_t count = accessor.at("count");
  const auto& view = document.at("bufferViews").at(accessor.at("bufferView").get<int>());
  if (view.value("buffer", 0) != 0)
  {
    throw std::runtime_error("only the binary chunk's buffer is read");
  }
  const std::size_t element = size * expected;
  const std::size_t stride = view.value("byteStride", element);
  const std::size_t start = view.value("byteOffset", std::size_t(0)) + accessor.value("byteOffset", std::size_t(0));
  if (count > 0 && start + (count - 1) * stride + element > bin.size())
  {
    throw std::runtime_error("accessor " + std::to_string(index) + " reaches beyond the binary chunk");
  }
  const int kept = components == 0 ? expected : components;
  std::vector<double> values;
  values.reserve(count * kept);
  for (std::size_t i = 0; i < count; ++i)
  {
    for (int c = 0; c < kept; ++c)
    {
      const char* at = bin.data() + start + i * stride + c * size;
      double v = 0.0;
      if (componentType == Float)
      {
        float f;
        std::memcpy(&f, at, 4);
        v = f;
      }
      else if (componentType == UnsignedInt)
      {
        std::uint32_t u;
        std::memcpy(&u, at, 4);
        v = u;
      }
      else if (componentType == UnsignedShort)
      {
        std::uint16_t u;
        std::memcpy(&u, at, 2);
        v = normalized ? u / 65535.0 : u;
      }
      else
      {
        const auto u = static_cast<unsigned char>(*at);
        v = normalized ? u / 255.0 : u;
      }
      values.push_back(v);
    }
  }
  return values;
}

std::vector<float> ToFloats(const std::vector<double>& values)
{
  return std::vector<float>(values.begin(), values.end());
}
} // namespace

std::vector<float> MorphAnimation::PositionsAt(std::size_t keyframe) const
{
  std::vector<float> positions = this->Positions;
  for (std::size_t k = 0; k < this->Targets.size(); ++k)
  {
    const float w = this->Weights.at(keyframe * this->Targets.size() + k);
    for (std::size_t i = 0; i < positions.size(); ++i)
    {
      positions[i] += w * this->Targets[k].Positions[i];
    }
  }
  return positions;
}

std::string Encode(const MorphAnimation& animation)
{
  const std::size_t n = animation.GetNumberOfVertices();
  CheckSize(animation.Positions.size(), 3 * n, "Positions");
  if (n == 0 || animation.Triangles.empty())
  {
    throw std::invalid_argument("a glTF mesh needs vertices and triangles");
  }
  if (!animation.Normals.empty())
  {
    CheckSize(animation.Normals.size(), 3 * n, "Normals");
  }
  if (!animation.Colors.empty())
  {
    CheckSize(animation.Colors.size(), 3 * n, "Colors");
  }
  if (animation.Triangles.size() % 3)
  {
    throw std::invalid_argument("Triangles holds a number of indices that is not a multiple of 3");
  }
  for (std::uint32_t index : animation.Triangles)
  {
    if (index >= n)
    {
      throw std::invalid_argument("a triangle names vertex " + std::to_string(index) + " of " + std::to_string(n));
    }
  }
  for (const MorphTarget& target : animation.Targets)
  {
    CheckSize(target.Positions.size(), 3 * n, "morph target " + target.Name);
    if (!target.Normals.empty() && !animation.Normals.empty())
    {
      CheckSize(target.Normals.size(), 3 * n, "morph target " + target.Name + "'s normals");
    }
    if (!target.Colors.empty())
    {
      if (animation.Colors.empty())
      {
        throw std::invalid_argument("morph target " + target.Name + " changes colours the mesh does not have");
      }
      CheckSize(target.Colors.size(), 3 * n, "morph target " + target.Name + "'s colours");
    }
  }
  CheckSize(animation.Weights.size(), animation.Times.size() * animation.Targets.size(), "Weights");
  for (std::size_t i = 1; i < animation.Times.size(); ++i)
  {
    if (!(animation.Times[i] > animation.Times[i - 1]))
    {
      throw std::invalid_argument("the animation's times do not increase at keyframe " + std::to_string(i));
    }
  }

  nlohmann::json document;
  document["asset"] = { { "version", "2.0" } };
  if (!animation.Generator.empty())
  {
    document["asset"]["generator"] = animation.Generator;
  }
  document["bufferViews"] = nlohmann::json::array();
  document["accessors"] = nlohmann::json::array();
  BufferBuilder buffer(document);

  nlohmann::json primitive = { { "mode", Triangles }, { "material", 0 } };
  primitive["attributes"]["POSITION"] = buffer.Add(animation.Positions, Float, "VEC3", 3, ArrayBuffer, true);
  if (!animation.Normals.empty())
  {
    primitive["attributes"]["NORMAL"] = buffer.Add(animation.Normals, Float, "VEC3", 3, ArrayBuffer, false);
  }
  if (!animation.Colors.empty())
  {
    primitive["attributes"]["COLOR_0"] = buffer.Add(animation.Colors, Float, "VEC3", 3, ArrayBuffer, false);
  }
  if (n - 1 <= Largest16BitIndex)
  {
    const std::vector<std::uint16_t> indices(animation.Triangles.begin(), animation.Triangles.end());
    primitive["indices"] = buffer.Add(indices, UnsignedShort, "SCALAR", 1, ElementArrayBuffer, false);
  }
  else
  {
    primitive["indices"] = buffer.Add(animation.Triangles, UnsignedInt, "SCALAR", 1, ElementArrayBuffer, false);
  }
  nlohmann::json mesh = { { "name", animation.Name } };
  if (!animation.Targets.empty())
  {
    nlohmann::json names = nlohmann::json::array();
    for (const MorphTarget& target : animation.Targets)
    {
      nlohmann::json entry;
      entry["POSITION"] = buffer.Add(target.Positions, Float, "VEC3", 3, ArrayBuffer, true);
      if (!target.Normals.empty() && !animation.Normals.empty())
      {
        entry["NORMAL"] = buffer.Add(target.Normals, Float, "VEC3", 3, ArrayBuffer, false);
      }
      if (!target.Colors.empty())
      {
        entry["COLOR_0"] = buffer.Add(target.Colors, Float, "VEC3", 3, ArrayBuffer, false);
      }
      primitive["targets"].push_back(entry);
      names.push_back(target.Name);
    }
    mesh["weights"] = std::vector<double>(animation.Targets.size(), 0.0);
    mesh["extras"]["targetNames"] = names;
  }
  mesh["primitives"] = nlohmann::json::array({ primitive });
  document["meshes"] = nlohmann::json::array({ mesh });
  // A matte, two-sided material: the registered face is an open surface seen from both sides.
  document["materials"] = nlohmann::json::array({ { { "name", "skin" }, { "doubleSided", true },
    { "pbrMetallicRoughness",
      { { "baseColorFactor", { 1.0, 1.0, 1.0, 1.0 } }, { "metallicFactor", 0.0 }, { "roughnessFactor", 0.8 } } } } });
  nlohmann::json node = { { "name", animation.Name }, { "mesh", 0 } };
  if (!animation.Matrix.empty())
  {
    CheckSize(animation.Matrix.size(), 16, "Matrix");
    node["matrix"] = animation.Matrix;
  }
  if (!animation.ExtrasJSON.empty())
  {
    node["extras"] = nlohmann::json::parse(animation.ExtrasJSON);
  }
  document["nodes"] = nlohmann::json::array({ node });
  document["scenes"] = nlohmann::json::array({ { { "nodes", { 0 } } } });
  document["scene"] = 0;
  if (!animation.Times.empty() && !animation.Targets.empty())
  {
    const int input = buffer.Add(animation.Times, Float, "SCALAR", 1, 0, true);
    const int output = buffer.Add(animation.Weights, Float, "SCALAR", 1, 0, false);
    document["animations"] = nlohmann::json::array({ { { "name", "speech" },
      { "samplers", { { { "input", input }, { "output", output }, { "interpolation", "LINEAR" } } } },
      { "channels", { { { "sampler", 0 }, { "target", { { "node", 0 }, { "path", "weights" } } } } } } } });
  }
  buffer.Pad();
  document["buffers"] = nlohmann::json::array({ { { "byteLength", buffer.Bytes.size() } } });

  std::string json = document.dump();
  while (json.size() % 4)
  {
    json.push_back(' '); // the JSON chunk is padded with spaces
  }
  std::string out;
  AppendWord(out, Magic);
  AppendWord(out, Version);
  AppendWord(out, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + buffer.Bytes.size()));
  AppendWord(out, static_cast<std::uint32_t>(json.size()));
  AppendWord(out, JSONChunk);
  out += json;
  AppendWord(out, static_cast<std::uint32_t>(buffer.Bytes.size()));
  AppendWord(out, BINChunk);
  out += buffer.Bytes;
  return out;
}

MorphAnimation Decode(const std::string& bytes)
{
  if (bytes.size() < 20 || ReadWord(bytes, 0) != Magic)
  {
    throw std::runtime_error("not a binary glTF file (no glTF header)");
  }
  if (ReadWord(bytes, 4) != Version)
  {
    throw std::runtime_error("glTF version " + std::to_string(ReadWord(bytes, 4)) + " is not read (only 2)");
  }
  if (ReadWord(bytes, 8) > bytes.size())
  {
    throw std::runtime_error("the file is shorter than its header says (truncated?)");
  }
  std::string json;
  std::string bin;
  for (std::size_t at = 12; at + 8 <= bytes.size();)
  {
    const std::size_t length = ReadWord(bytes, at);
    const std::uint32_t type = ReadWord(bytes, at + 4);
    if (at + 8 + length > bytes.size())
    {
      throw std::runtime_error("a chunk reaches beyond the end of the file (truncated?)");
    }
    if (type == JSONChunk && json.empty())
    {
      json = bytes.substr(at + 8, length);
    }
    else if (type == BINChunk && bin.empty())
    {
      bin = bytes.substr(at + 8, length);
    }
    at += 8 + length;
  }
  nlohmann::json document;
  try
  {
    document = nlohmann::json::parse(json);
  }
  catch (const nlohmann::json::exception& e)
  {
    throw std::runtime_error(std::string("the JSON chunk does not parse: ") + e.what());
  }
  MorphAnimation animation;
  try
  {
    animation.Generator = document.at("asset").value("generator", "");
    const auto& meshes = document.at("meshes");
    if (meshes.size() != 1 || meshes[0].at("primitives").size() != 1)
    {
      throw std::runtime_error("only files of one mesh with one primitive are read");
    }
    const auto& mesh = meshes[0];
    const auto& primitive = mesh["primitives"][0];
    if (primitive.value("mode", Triangles) != Triangles || !primitive.contains("indices"))
    {
      throw std::runtime_error("only indexed triangles are read");
    }
    animation.Name = mesh.value("name", "");
    const auto& attributes = primitive.at("attributes");
    animation.Positions = ToFloats(ReadAccessor(document, bin, attributes.at("POSITION"), 3));
    if (attributes.contains("NORMAL"))
    {
      animation.Normals = ToFloats(ReadAccessor(document, bin, attributes["NORMAL"], 3));
    }
    if (attributes.contains("COLOR_0"))
    {
      animation.Colors = ToFloats(ReadAccessor(document, bin, attributes["COLOR_0"], 3));
    }
    for (double index : ReadAccessor(document, bin, primitive["indices"], 1))
    {
      animation.Triangles.push_back(static_cast<std::uint32_t>(index));
    }
    if (primitive.contains("targets"))
    {
      const auto& targets = primitive["targets"];
      for (std::size_t k = 0; k < targets.size(); ++k)
      {
        MorphTarget target;
        target.Name = "target" + std::to_string(k);
        if (mesh.contains("extras") && mesh["extras"].contains("targetNames"))
        {
          target.Name = mesh["extras"]["targetNames"].at(k).get<std::string>();
        }
        target.Positions = ToFloats(ReadAccessor(document, bin, targets[k].at("POSITION"), 3));
        if (targets[k].contains("NORMAL"))
        {
          target.Normals = ToFloats(ReadAccessor(document, bin, targets[k]["NORMAL"], 3));
        }
        if (targets[k].contains("COLOR_0"))
        {
          target.Colors = ToFloats(ReadAccessor(document, bin, targets[k]["COLOR_0"], 3));
        }
        animation.Targets.push_back(std::move(target));
      }
    }
    if (document.contains("nodes") && !document["nodes"].empty())
    {
      const auto& node = document["nodes"][0];
      if (node.contains("extras"))
      {
        animation.ExtrasJSON = node["extras"].dump();
      }
      if (node.contains("matrix"))
      {
        animation.Matrix = node["matrix"].get<std::vector<double>>();
      }
    }
    if (document.contains("animations"))
    {
      for (const auto& clip : document["animations"])
      {
        for (const auto& channel : clip.at("channels"))
        {
          if (channel.at("target").value("path", "") != "weights")
          {
            continue;
          }
          const auto& sampler = clip.at("samplers").at(channel.at("sampler").get<int>());
          if (sampler.value("interpolation", "LINEAR") == "CUBICSPLINE")
          {
            throw std::runtime_error("cubic-spline weight animations are not read");
          }
          animation.Times = ToFloats(ReadAccessor(document, bin, sampler.at("input"), 1));
          animation.Weights = ToFloats(ReadAccessor(document, bin, sampler.at("output"), 1));
          break;
        }
        if (!animation.Times.empty())
        {
          break;
        }
      }
    }
  }
  catch (const nlohmann::json::exception& e)
  {
    throw std::runtime_error(std::string("the glTF document lacks what a mesh needs: ") + e.what());
  }
  const std::size_t n = animation.GetNumberOfVertices();
  for (std::uint32_t index : animation.Triangles)
  {
    if (index >= n)
    {
      throw std::runtime_error("a triangle names a vertex the mesh does not have");
    }
  }
  for (const MorphTarget& target : animation.Targets)
  {
    if (target.Positions.size() != animation.Positions.size())
    {
      throw std::runtime_error("morph target " + target.Name + " has another number of vertices than the mesh");
    }
  }
  if (animation.Weights.size() != animation.Times.size() * animation.Targets.size())
  {
    throw std::runtime_error("the weight animation does not give one weight per target per keyframe");
  }
  return animation;
}
} // namespace gltf
} // namespace articulate
