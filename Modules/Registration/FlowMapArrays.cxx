#include "FlowMapArrays.h"

#include "ArticulateArrayNames.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace articulate
{
namespace
{
void CheckFlat(vtkImageData* image, const std::string& what)
{
  if (!image || image->GetNumberOfPoints() == 0)
  {
    throw std::runtime_error(what + " is empty");
  }
  const int* d = image->GetDimensions();
  if (d[2] != 1)
  {
    throw std::runtime_error(what + " is a volume (" + std::to_string(d[2]) + " slices): maps are 2D");
  }
}

void ReadValid(vtkImageData* image, FlowMap& map)
{
  vtkDataArray* valid = image->GetPointData()->GetArray(names::Valid);
  if (!valid)
  {
    return;
  }
  map.Valid.resize(static_cast<std::size_t>(image->GetNumberOfPoints()));
  for (vtkIdType k = 0; k < image->GetNumberOfPoints(); ++k)
  {
    map.Valid[static_cast<std::size_t>(k)] = valid->GetComponent(k, 0) != 0 ? 1 : 0;
  }
}

void AddChannels(vtkDataArray* array, FlowMap& map)
{
  const vtkIdType n = array->GetNumberOfTuples();
  for (int c = 0; c < array->GetNumberOfComponents(); ++c)
  {
    std::vector<float> channel(static_cast<std::size_t>(n));
    for (vtkIdType k = 0; k < n; ++k)
    {
      channel[static_cast<std::size_t>(k)] = static_cast<float>(array->GetComponent(k, c));
    }
    map.Channels.push_back(std::move(channel));
  }
}
} // namespace

FlowMap ReadFlowMap(vtkImageData* image, const std::vector<std::string>& arrays, const std::string& what)
{
  CheckFlat(image, what);
  FlowMap map;
  map.Width = image->GetDimensions()[0];
  map.Height = image->GetDimensions()[1];
  for (const std::string& name : arrays)
  {
    vtkDataArray* array = image->GetPointData()->GetArray(name.c_str());
    if (!array)
    {
      throw std::runtime_error(what + " has no point array '" + name + "'");
    }
    AddChannels(array, map);
  }
  ReadValid(image, map);
  // A NaN in a matched channel turns every comparison with it false, and the
  // flow comes out plausible but made up: such a cell must be marked invalid.
  std::size_t notFinite = 0;
  std::string first;
  const std::size_t cells = static_cast<std::size_t>(map.Width) * static_cast<std::size_t>(map.Height);
  for (std::size_t k = 0; k < cells; ++k)
  {
    const bool bad = std::any_of(map.Channels.begin(), map.Channels.end(),
      [k](const std::vector<float>& channel) { return k < channel.size() && !std::isfinite(channel[k]); });
    if (bad && (map.Valid.empty() || map.Valid[k]) && notFinite++ == 0)
    {
      first = "cell " + std::to_string(k % static_cast<std::size_t>(map.Width)) + "," +
        std::to_string(k / static_cast<std::size_t>(map.Width));
    }
  }
  if (notFinite > 0)
  {
    throw std::runtime_error(what + ": a value that is not a finite number (NaN or infinite) at " + first +
      " of a channel it is matched on (valid cells holding one: " + std::to_string(notFinite) +
      "); mark such cells invalid (Valid = 0)");
  }
  return map;
}

FlowMap ReadAllArrays(
  vtkImageData* image, std::vector<std::string>& names, std::vector<int>& components, const std::string& what)
{
  CheckFlat(image, what);
  FlowMap map;
  map.Width = image->GetDimensions()[0];
  map.Height = image->GetDimensions()[1];
  names.clear();
  components.clear();
  vtkPointData* pd = image->GetPointData();
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = pd->GetArray(a);
    if (!array || !array->GetName() || std::string(array->GetName()) == names::Valid)
    {
      continue;
    }
    names.emplace_back(array->GetName());
    components.push_back(array->GetNumberOfComponents());
    AddChannels(array, map);
  }
  ReadValid(image, map);
  return map;
}

void WriteFlowMapArrays(
  vtkImageData* image, const FlowMap& map, const std::vector<std::string>& names, const std::vector<int>& components)
{
  const vtkIdType n = static_cast<vtkIdType>(map.Width) * map.Height;
  std::size_t channel = 0;
  for (std::size_t a = 0; a < names.size(); ++a)
  {
    vtkNew<vtkFloatArray> array;
    array->SetName(names[a].c_str());
    array->SetNumberOfComponents(components[a]);
    array->SetNumberOfTuples(n);
    for (int c = 0; c < components[a]; ++c, ++channel)
    {
      for (vtkIdType k = 0; k < n; ++k)
      {
        array->SetTypedComponent(k, c, map.Channels[channel][static_cast<std::size_t>(k)]);
      }
    }
    image->GetPointData()->AddArray(array);
  }
  vtkNew<vtkUnsignedCharArray> valid;
  valid->SetName(names::Valid);
  valid->SetNumberOfTuples(n);
  for (vtkIdType k = 0; k < n; ++k)
  {
    valid->SetValue(k, map.Valid.empty() ? 1 : map.Valid[static_cast<std::size_t>(k)]);
  }
  image->GetPointData()->AddArray(valid);
}

FlowField ReadFlowField(vtkImageData* image, const std::string& what)
{
  CheckFlat(image, what);
  vtkDataArray* flow = image->GetPointData()->GetArray(names::Flow);
  if (!flow || flow->GetNumberOfComponents() < 2)
  {
    throw std::runtime_error(what + " has no 2-component point array 'Flow'");
  }
  FlowField f;
  f.Width = image->GetDimensions()[0];
  f.Height = image->GetDimensions()[1];
  const vtkIdType n = image->GetNumberOfPoints();
  f.U.resize(static_cast<std::size_t>(n));
  f.V.resize(static_cast<std::size_t>(n));
  for (vtkIdType k = 0; k < n; ++k)
  {
    f.U[static_cast<std::size_t>(k)] = static_cast<float>(flow->GetComponent(k, 0));
    f.V[static_cast<std::size_t>(k)] = static_cast<float>(flow->GetComponent(k, 1));
  }
  if (vtkDataArray* reliable = image->GetPointData()->GetArray("Reliable"))
  {
    f.Reliable.resize(static_cast<std::size_t>(n));
    for (vtkIdType k = 0; k < n; ++k)
    {
      f.Reliable[static_cast<std::size_t>(k)] = reliable->GetComponent(k, 0) != 0 ? 1 : 0;
    }
  }
  return f;
}

void WriteFlowField(vtkImageData* image, const FlowField& f)
{
  const vtkIdType n = static_cast<vtkIdType>(f.U.size());
  vtkNew<vtkFloatArray> flow;
  flow->SetName(names::Flow);
  flow->SetNumberOfComponents(2);
  flow->SetNumberOfTuples(n);
  for (vtkIdType k = 0; k < n; ++k)
  {
    flow->SetTypedComponent(k, 0, f.U[static_cast<std::size_t>(k)]);
    flow->SetTypedComponent(k, 1, f.V[static_cast<std::size_t>(k)]);
  }
  image->GetPointData()->AddArray(flow);
  if (!f.Reliable.empty())
  {
    vtkNew<vtkUnsignedCharArray> reliable;
    reliable->SetName("Reliable");
    reliable->SetNumberOfTuples(n);
    std::copy(f.Reliable.begin(), f.Reliable.end(), reliable->GetPointer(0));
    image->GetPointData()->AddArray(reliable);
  }
}
void RequestWholeExtents(vtkInformationVector** inputVector, int ports)
{
  for (int port = 0; port < ports; ++port)
  {
    if (vtkInformation* in = inputVector[port]->GetInformationObject(0))
    {
      in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), in->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
    }
  }
}
} // namespace articulate
