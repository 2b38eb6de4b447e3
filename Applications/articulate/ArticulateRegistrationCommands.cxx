#include "ArticulateRegistrationCommands.h"

#include "vtkArticulateArrayNames.h"
#include "vtkDataArray.h"
#include "vtkFlowMapArrays.h"
#include "vtkImageData.h"
#include "vtkImageReader2.h"
#include "vtkImageReader2Factory.h"
#include "vtkNew.h"
#include "vtkOpticalFlow.h"
#include "vtkOpticalFlowEstimation.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLImageDataWriter.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

namespace articulate
{
namespace cli
{
namespace
{
struct FlowOptions
{
  std::string A, B, Out, Channels;
  int Levels = 3, Window = 5, Iterations = 3, Sweeps = 30;
  double Contrast = 0.01;
  bool Laplacian = false;
};

bool EndsWith(const std::string& s, const std::string& end)
{
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

// A map (.vti) or any image VTK reads (PNG, JPEG, TIFF, PNM, ...).
vtkSmartPointer<vtkImageData> ReadMap(const std::string& file)
{
  if (!Exists(file))
  {
    throw CommandError(file + ": no such file");
  }
  vtkSmartPointer<vtkImageData> image;
  if (EndsWith(file, ".vti"))
  {
    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    image = reader->GetOutput();
  }
  else
  {
    // The factory asks every reader whether it can read the file; some warn.
    const int warnings = vtkObject::GetGlobalWarningDisplay();
    vtkObject::GlobalWarningDisplayOff();
    vtkSmartPointer<vtkImageReader2> reader;
    reader.TakeReference(vtkImageReader2Factory::CreateImageReader2(file.c_str()));
    vtkObject::SetGlobalWarningDisplay(warnings);
    if (!reader)
    {
      throw CommandError(file + ": not an image VTK can read (PNG, JPEG, TIFF, PNM, BMP) nor a .vti map");
    }
    reader->SetFileName(file.c_str());
    reader->Update();
    image = reader->GetOutput();
  }
  if (!image || image->GetNumberOfPoints() == 0)
  {
    throw CommandError(file + ": could not be read (empty or damaged)");
  }
  if (image->GetDimensions()[2] != 1)
  {
    throw CommandError(file + ": a volume, not a 2D map");
  }
  return image;
}

// The channels to match: as asked; else a map's Radius and Texture; else the
// image's scalars (all their components).
std::vector<std::string> ChannelsOf(vtkImageData* image, const std::string& asked, const std::string& file)
{
  std::vector<std::string> names;
  if (!asked.empty())
  {
    std::stringstream in(asked);
    std::string name;
    while (std::getline(in, name, ','))
    {
      if (!image->GetPointData()->GetArray(name.c_str()))
      {
        throw CommandError(file + ": no point array '" + name + "' (--channels)");
      }
      names.push_back(name);
    }
    return names;
  }
  if (image->GetPointData()->GetArray(names::Radius) && image->GetPointData()->GetArray(names::Texture))
  {
    return { names::Radius, names::Texture };
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars)
  {
    scalars = image->GetPointData()->GetArray(0);
  }
  if (!scalars || !scalars->GetName())
  {
    throw CommandError(file + ": no array to match");
  }
  return { scalars->GetName() };
}

void RunFlow(const FlowOptions& o)
{
  if (!EndsWith(o.Out, ".flo") && !EndsWith(o.Out, ".vti"))
  {
    throw CommandError("--out '" + o.Out + "': give a .flo (Middlebury) or .vti (flow field) file");
  }
  vtkSmartPointer<vtkImageData> a = ReadMap(o.A), b = ReadMap(o.B);
  const int* da = a->GetDimensions();
  const int* db = b->GetDimensions();
  if (da[0] != db[0] || da[1] != db[1])
  {
    throw CommandError(o.A + " is " + std::to_string(da[0]) + "x" + std::to_string(da[1]) + ", " + o.B + " " +
      std::to_string(db[0]) + "x" + std::to_string(db[1]) + ": the two must be the same size");
  }
  const std::vector<std::string> channels = ChannelsOf(a, o.Channels, o.A);
  for (const std::string& name : channels)
  {
    if (!b->GetPointData()->GetArray(name.c_str()))
    {
      throw CommandError(o.B + ": no point array '" + name + "' (" + o.A + " has it)");
    }
  }
  vtkNew<vtkOpticalFlow> flow;
  flow->GlobalWarningDisplayOff();
  flow->SetInputData(0, a);
  flow->SetInputData(1, b);
  for (const std::string& name : channels)
  {
    flow->AddChannel(name.c_str());
  }
  flow->SetPyramidLevels(o.Levels);
  flow->SetWindowSize(o.Window);
  flow->SetIterations(o.Iterations);
  flow->SetRelaxationSweeps(o.Sweeps);
  flow->SetMinimumContrast(o.Contrast);
  flow->SetPyramidType(o.Laplacian ? vtkOpticalFlow::LAPLACIAN : vtkOpticalFlow::GAUSSIAN);
  flow->Update();
  if (*flow->GetErrorMessage())
  {
    throw CommandError(flow->GetErrorMessage());
  }
  vtkImageData* field = flow->GetOutput();
  const FlowField f = ReadFlowField(field, "the flow");
  if (EndsWith(o.Out, ".flo"))
  {
    WriteFlo(o.Out, f);
  }
  else
  {
    // Written beside, then renamed: nothing half-written under the name.
    const std::string partial = o.Out + ".partial";
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetInputData(field);
    writer->SetFileName(partial.c_str());
    if (!writer->Write() || std::rename(partial.c_str(), o.Out.c_str()) != 0)
    {
      std::remove(partial.c_str());
      throw CommandError(o.Out + ": could not be written");
    }
  }
  double mean = 0;
  long reliable = 0;
  for (std::size_t c = 0; c < f.U.size(); ++c)
  {
    mean += std::hypot(f.U[c], f.V[c]);
    reliable += f.Reliable.empty() ? 0 : f.Reliable[c];
  }
  char line[256];
  std::snprintf(line, sizeof(line), "[flow] %dx%d, mean displacement %.2f px, %.0f%% of the vectors reliable -> %s", f.Width,
    f.Height, mean / std::max<std::size_t>(1, f.U.size()), 100.0 * reliable / std::max<std::size_t>(1, f.U.size()),
    o.Out.c_str());
  Say(line);
}
} // namespace

void AddRegistrationCommands(CLI::App& app, std::vector<Command>& commands)
{
  auto o = std::make_shared<FlowOptions>();
  auto* f = app.add_subcommand("flow",
    "Optical flow between two images or cylindrical maps (thesis 4.1, 8.2): where each pixel of A is found in B, "
    "as a Middlebury .flo (or a .vti flow field)");
  f->add_option("a", o->A, "The first image or map (.vti, PNG, JPEG, TIFF, PNM)")->required();
  f->add_option("b", o->B, "The second, of the same size")->required();
  f->add_option("-o,--out", o->Out, "Output .flo or .vti")->required();
  f->add_option("--channels", o->Channels,
    "Point arrays to match, comma-separated (default: Radius,Texture of a map, else the image's scalars)");
  f->add_option("--levels", o->Levels, "Pyramid levels")->capture_default_str()->check(CLI::Range(1, 8));
  f->add_flag("--laplacian", o->Laplacian, "Laplacian pyramid (sharp features lead; default Gaussian)");
  f->add_option("--window", o->Window, "Least-squares window, odd")->capture_default_str();
  f->add_option("--iterations", o->Iterations, "Warping iterations per level")->capture_default_str()->check(CLI::Range(1, 100));
  f->add_option("--relaxation", o->Sweeps, "Relaxation sweeps after each level")->capture_default_str();
  f->add_option("--contrast", o->Contrast, "Smallest contrast of a reliable vector")->capture_default_str();
  commands.push_back({ f, [o] { RunFlow(*o); } });
}
} // namespace cli
} // namespace articulate
