// A synthetic structured-light stack for the Acquisition tests: x coded by 5
// Gray bits of 32 px cells, a 4-step set of period 32 and a 3-step set of
// period 8; y by 4 bits of 32 px and a 4-step set of period 32; 8-bit images
// with optional camera noise, rendered from the projector coordinates each
// pixel sees.
#ifndef ArticulateAcquisitionTestStack_h
#define ArticulateAcquisitionTestStack_h

#include "StructuredLightDecoding.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace articulate_test
{
constexpr double Pi = 3.14159265358979323846;

// The description of a stack: x coded by 5 Gray bits of 32 px cells, a 4-step
// set of period 32 and a 3-step set of period 8; y by 4 bits of 32 px and a
// 4-step set of period 32.
inline const char* const Description = R"({
  "format": "articulate-patterns", "version": 1, "projector_size": [1024, 512],
  "gray_cell": { "x": 32, "y": 32 },
  "images": [ %IMAGES% ] })";

struct Stack
{
  std::vector<articulate::PatternImage> Images;
  std::vector<std::vector<float>> Pixels;
};

// Camera images of the stack for the projector coordinates each pixel sees.
inline Stack Render(const std::vector<double>& trueX, const std::vector<double>& trueY, double noise, unsigned seed)
{
  Stack s;
  auto add = [&](articulate::PatternImage p) {
    std::mt19937 random(seed + static_cast<unsigned>(s.Images.size()));
    std::normal_distribution<double> gauss(0.0, noise);
    std::vector<float> pixels(trueX.size());
    for (std::size_t k = 0; k < pixels.size(); ++k)
    {
      const double c = p.Axis == 0 ? trueX[k] : trueY[k];
      double v = 0.0;
      if (p.Kind == articulate::PatternImage::Sinusoid)
      {
        v = 120.0 + 80.0 * std::cos(2 * Pi * c / p.Period + p.Shift);
      }
      else
      {
        const unsigned cell = static_cast<unsigned>(c / 32.0);
        const unsigned gray = cell ^ (cell >> 1);
        const int bits = p.Axis == 0 ? 5 : 4;
        const bool on = (gray >> (bits - 1 - p.Bit)) & 1u;
        v = (on != p.Inverse) ? 200.0 : 40.0;
      }
      pixels[k] = static_cast<float>(std::min(255.0, std::max(0.0, std::round(v + gauss(random)))));
    }
    s.Images.push_back(p);
    s.Pixels.push_back(pixels);
  };
  for (int axis = 0; axis < 2; ++axis)
  {
    for (int b = 0; b < (axis == 0 ? 5 : 4); ++b)
    {
      for (bool inverse : { false, true })
      {
        articulate::PatternImage p;
        p.Kind = articulate::PatternImage::Gray;
        p.Axis = axis;
        p.Bit = b;
        p.Inverse = inverse;
        add(p);
      }
    }
    for (int k = 0; k < 4; ++k)
    {
      articulate::PatternImage p;
      p.Kind = articulate::PatternImage::Sinusoid;
      p.Axis = axis;
      p.Period = 32.0;
      p.Shift = k * Pi / 2;
      add(p);
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    articulate::PatternImage p;
    p.Kind = articulate::PatternImage::Sinusoid;
    p.Axis = 0;
    p.Period = 8.0;
    p.Shift = (k - 1) * 2 * Pi / 3;
    add(p);
  }
  return s;
}

inline std::string DescriptionOf(const Stack& s)
{
  std::string images;
  for (std::size_t i = 0; i < s.Images.size(); ++i)
  {
    const auto& p = s.Images[i];
    char entry[256];
    if (p.Kind == articulate::PatternImage::Gray)
    {
      std::snprintf(entry, sizeof(entry), "{\"file\": \"img%02zu.png\", \"kind\": \"gray\", \"axis\": \"%s\", \"bit\": %d, \"inverse\": %s}",
        i, p.Axis ? "y" : "x", p.Bit, p.Inverse ? "true" : "false");
    }
    else
    {
      std::snprintf(entry, sizeof(entry), "{\"file\": \"img%02zu.png\", \"kind\": \"sinusoid\", \"axis\": \"%s\", \"period\": %g, \"shift\": %.10g}",
        i, p.Axis ? "y" : "x", p.Period, p.Shift * 180.0 / Pi);
    }
    images += (i ? ", " : "") + std::string(entry);
  }
  std::string d = Description;
  d.replace(d.find("%IMAGES%"), 8, images);
  return d;
}

inline void WritePNG(const std::string& file, const std::vector<float>& pixels, int width, int height)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(width, height, 1);
  vtkNew<vtkUnsignedCharArray> a;
  a->SetNumberOfTuples(static_cast<vtkIdType>(pixels.size()));
  for (std::size_t k = 0; k < pixels.size(); ++k)
  {
    a->SetValue(static_cast<vtkIdType>(k), static_cast<unsigned char>(pixels[k]));
  }
  image->GetPointData()->SetScalars(a);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(file.c_str());
  writer->Write();
}
// Writes the stack's images and description into a folder.
inline void WriteStack(const Stack& s, const std::string& folder, int width, int height)
{
  ::mkdir(folder.c_str(), 0755);
  for (std::size_t i = 0; i < s.Pixels.size(); ++i)
  {
    char name[32];
    std::snprintf(name, sizeof(name), "/img%02zu.png", i);
    WritePNG(folder + name, s.Pixels[i], width, height);
  }
  std::ofstream(folder + "/patterns.json") << DescriptionOf(s);
}
} // namespace articulate_test

#endif
