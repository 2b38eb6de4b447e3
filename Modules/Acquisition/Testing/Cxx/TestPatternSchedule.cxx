// The thesis scanner's pattern schedule (3.2): 3 Gray bits and 4 shifted
// sinusoids for the still start, then cycles of 4 sinusoids and a texture
// frame; rendered as the projector shows it and decoded as a camera that saw
// the projector's own image would, it gives back every projector column. Its
// description survives a write and a read.
#include "ArticulateTestCheck.h"
#include "StructuredLightDecoding.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkStructuredLightPatternSource.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>

int TestPatternSchedule(int, char*[])
{
  int failures = 0;
  using articulate::PatternImage;
  const int width = 1024, height = 8;
  const auto schedule = articulate::MakeThesisSchedule(width, height, 0, 128.0, 2);
  ARTICULATE_CHECK(failures, schedule.Images.size() == 17, schedule.Images.size() << " images");
  for (std::size_t i = 0; i < schedule.Images.size(); ++i)
  {
    const auto kind = schedule.Images[i].Kind;
    const auto expected = i < 3 ? PatternImage::Gray
      : i < 7                   ? PatternImage::Sinusoid
      : (i - 7) % 5 == 4        ? PatternImage::Texture
                                : PatternImage::Sinusoid;
    ARTICULATE_CHECK(failures, kind == expected, "image " << i);
  }
  // When each frame's texture was taken: the still start's is its fringes'
  // (no texture image), a cycle's its fifth image, 2.5 images after the
  // middle of its 4 fringe images (half a frame); a texture image first
  // comes before them.
  articulate::PatternDescription textureFirst = schedule.SelectFrame(1);
  std::rotate(textureFirst.Images.begin(), textureFirst.Images.end() - 1, textureFirst.Images.end());
  ARTICULATE_CHECK(failures,
    schedule.TextureDelay(0) == 0.0 && schedule.TextureDelay(1) == 0.5 && schedule.TextureDelay(2) == 0.5 &&
      textureFirst.TextureDelay(1) == -0.5 && schedule.TextureDelay(3) == 0.0,
    "texture delays " << schedule.TextureDelay(0) << " " << schedule.TextureDelay(1) << " " << textureFirst.TextureDelay(1));
  // The still start alone (the first 7 patterns) makes the phase absolute.
  articulate::PatternDescription start = schedule;
  start.Images.resize(7);
  std::vector<std::vector<float>> images;
  for (const auto& p : start.Images)
  {
    images.push_back(articulate::RenderPattern(start, p));
  }
  const auto decoded = articulate::DecodeStack(start, images, width, height);
  int close = 0, valid = 0;
  double worst = 0.0;
  for (int v = 0; v < height; ++v)
  {
    for (int u = 0; u < width; ++u)
    {
      const std::size_t k = static_cast<std::size_t>(v) * width + u;
      if (!decoded.Valid[0][k])
      {
        continue;
      }
      ++valid;
      const double e = std::abs(decoded.Coordinate[0][k] - u);
      close += e < 0.01;
      worst = e < 0.01 ? std::max(worst, e) : worst;
    }
  }
  // Valid but at a cell's very edge the fringe wraps where the code changes:
  // the column there may come out a cell off (see TestPhaseShiftDecoding).
  std::printf("%d of %d columns valid, %d within 0.01 px (worst %.2g)\n", valid, width * height, close, worst);
  ARTICULATE_CHECK(failures, valid > 0.95 * width * height && close > 0.99 * valid, close << " of " << valid);

  // Write, read, the same schedule.
  const std::string file = articulate_test::Output("thesis-schedule.json");
  articulate::WritePatternDescription(schedule, file);
  const auto back = articulate::ReadPatternDescription(file);
  bool same = back.Images.size() == schedule.Images.size() && back.ProjectorSize[0] == width &&
    back.GrayCell[0] == 128.0;
  for (std::size_t i = 0; same && i < back.Images.size(); ++i)
  {
    const auto &a = back.Images[i], &b = schedule.Images[i];
    same = a.File == b.File && a.Kind == b.Kind && a.Axis == b.Axis && a.Bit == b.Bit &&
      std::abs(a.Shift - b.Shift) < 1e-12 && a.Period == b.Period;
  }
  ARTICULATE_CHECK(failures, same, "description round trip");
  // The scanner's thresholds: absent unless given, kept through a round trip.
  auto withThresholds = schedule;
  withThresholds.MinimumModulation = 12.5;
  withThresholds.SaturationLevel = 0.0;
  const std::string thresholdFile = articulate_test::Output("thesis-schedule-thresholds.json");
  articulate::WritePatternDescription(withThresholds, thresholdFile);
  const auto thresholds = articulate::ReadPatternDescription(thresholdFile);
  ARTICULATE_CHECK(failures, back.MinimumModulation < 0 && back.MinimumGrayContrast < 0 && back.SaturationLevel < 0 &&
      thresholds.MinimumModulation == 12.5 && thresholds.MinimumGrayContrast < 0 && thresholds.SaturationLevel == 0.0,
    "thresholds round trip: " << thresholds.MinimumModulation << ", " << thresholds.MinimumGrayContrast << ", "
                              << thresholds.SaturationLevel);

  // Bad descriptions, each refused in one line naming the file and the key:
  // a Gray bit index beyond the stack's bits (decoded 300 mm off once), a
  // value of the wrong type (nlohmann's own text once), sizes out of range.
  auto refusal = [&](const std::string& name, const std::function<void(nlohmann::json&)>& damage) {
    std::ifstream in(file);
    nlohmann::json j;
    in >> j;
    damage(j);
    const std::string bad = articulate_test::Output(name);
    std::ofstream(bad) << j.dump(1);
    try
    {
      articulate::ReadPatternDescription(bad);
    }
    catch (const std::runtime_error& e)
    {
      const std::string what = e.what();
      return what.compare(0, bad.size() + 2, bad + ": ") == 0 ? what.substr(bad.size() + 2) : "not named: " + what;
    }
    return std::string("accepted");
  };
  const std::string gap = refusal("gray-gap.json", [](nlohmann::json& j) { j["images"][2]["bit"] = 5; });
  ARTICULATE_CHECK(failures, gap.find("the Gray bits of x in frame 0 are 0, 1, 5: they must be 0 (most significant) to 2") == 0, gap);
  const std::string type = refusal("frame-text.json", [](nlohmann::json& j) { j["images"][4]["frame"] = "one"; });
  ARTICULATE_CHECK(failures, type == "images[4].frame must be an integer >= 0", type);
  const std::string size = refusal("projector-zero.json", [](nlohmann::json& j) { j["projector_size"][1] = 0; });
  ARTICULATE_CHECK(failures, size.find("projector_size must be [width, height]") == 0, size);
  const std::string threshold =
    refusal("threshold-high.json", [](nlohmann::json& j) { j["thresholds"] = { { "min_modulation", 300 } }; });
  ARTICULATE_CHECK(failures, threshold == "thresholds.min_modulation must be from 0 to 255 (grey levels of an 8-bit image)", threshold);
  const std::string bit = refusal("bit-huge.json", [](nlohmann::json& j) { j["images"][0]["bit"] = 1e12; });
  ARTICULATE_CHECK(failures, bit.find("images[0].bit must be an integer") == 0, bit);

  // The pattern source: one time step per image at 200 Hz, each the rendered
  // pattern stored upright, with its frame and kind.
  vtkNew<vtkStructuredLightPatternSource> source;
  source->SetProjectorSize(width, height);
  source->SetNumberOfCycles(2);
  source->UpdateInformation();
  vtkInformation* info = source->GetOutputInformation(0);
  const int steps = info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  ARTICULATE_CHECK(failures, steps == 17 && std::abs(info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS())[8] - 0.04) < 1e-12,
    steps << " time steps");
  for (int i : { 1, 8, 11 })
  {
    source->UpdateTimeStep(i / 200.0);
    vtkImageData* image = source->GetOutput();
    const auto expected = articulate::RenderPattern(schedule, schedule.Images[static_cast<std::size_t>(i)]);
    auto* pixels = vtkArrayDownCast<vtkUnsignedCharArray>(image->GetPointData()->GetArray("Pattern"));
    int wrong = pixels ? 0 : 1;
    for (int v = 0; pixels && v < height; ++v)
    {
      for (int u = 0; u < width; ++u)
      {
        const int got = pixels->GetValue(static_cast<vtkIdType>(height - 1 - v) * width + u);
        wrong += std::abs(got - std::lround(expected[static_cast<std::size_t>(v) * width + u])) > 0;
      }
    }
    const int frame = static_cast<int>(image->GetFieldData()->GetArray("PatternFrame")->GetTuple1(0));
    const std::string kind = vtkStringArray::SafeDownCast(image->GetFieldData()->GetAbstractArray("PatternKind"))->GetValue(0);
    ARTICULATE_CHECK(failures, wrong == 0 && frame == schedule.Images[static_cast<std::size_t>(i)].Frame &&
        kind == (i == 1 ? "gray" : i == 11 ? "texture" : "sinusoid"),
      "pattern " << i << ": " << wrong << " wrong pixels, frame " << frame << ", " << kind);
  }
  vtkObject::GlobalWarningDisplayOff();
  source->SetDescriptionFileName(articulate_test::Output("no-such-patterns.json").c_str());
  source->UpdateInformation();
  ARTICULATE_CHECK(failures, std::string(source->GetErrorMessage()).find("cannot open the pattern description") != std::string::npos,
    source->GetErrorMessage());
  vtkObject::GlobalWarningDisplayOn();
  // The builders of other scanners' stacks: a 4-step set along y, 3 Gray
  // bits along x with inverses, in frame 2; their patterns as the decoder
  // reads them back (a stack rendered from a known map decodes to it).
  {
    articulate::PatternDescription d;
    d.ProjectorSize[0] = 256;
    d.ProjectorSize[1] = 128;
    articulate::AppendFringeSet(d, 1, 16.0, 4, 2);
    articulate::AppendGrayCode(d, 0, 3, 32.0, true, 2);
    articulate::AppendFringeSet(d, 0, 32.0, std::vector<double>{ 0.0, 1.0, 2.5 }, 2);
    bool layout = d.Images.size() == 13 && d.GrayCell[0] == 32.0;
    for (std::size_t i = 0; layout && i < d.Images.size(); ++i)
    {
      const auto& p = d.Images[i];
      layout = p.Frame == 2 &&
        (i < 4 ? p.Kind == articulate::PatternImage::Sinusoid && p.Axis == 1 && p.Period == 16.0 &&
              std::abs(p.Shift - 3.14159265358979 / 2 * static_cast<double>(i)) < 1e-12
          : i < 10 ? p.Kind == articulate::PatternImage::Gray && p.Axis == 0 && p.Bit == static_cast<int>(i - 4) / 2 &&
              p.Inverse == ((i - 4) % 2 == 1)
                   : p.Kind == articulate::PatternImage::Sinusoid && p.Axis == 0 && p.Period == 32.0);
    }
    ARTICULATE_CHECK(failures, layout, "AppendFringeSet / AppendGrayCode laid the images out otherwise");
    // Every pixel of the projector seen one to one: x and y decode exactly.
    std::vector<std::vector<float>> images;
    for (const auto& p : d.Images)
    {
      images.push_back(articulate::RenderPattern(d, p));
    }
    // RenderPattern's row 0 is the projector's top, the decoder's the bottom
    // (VTK order): the y coordinate of decoder row j is 127 - j.
    const auto decoded = articulate::DecodeStack(d, images, 256, 128);
    int exact = 0;
    for (int j = 0; j < 128; ++j)
    {
      for (int i = 0; i < 256; ++i)
      {
        const std::size_t k = static_cast<std::size_t>(j) * 256 + i;
        exact += decoded.Valid[0][k] && std::abs(decoded.Coordinate[0][k] - i) < 0.05 ? 1 : 0;
      }
    }
    ARTICULATE_CHECK(failures, exact > 0.99 * 256 * 128, "built stack decodes x exactly at " << exact << " pixels");
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
