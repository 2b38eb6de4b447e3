// Decoding against truth: a stack rendered from a known projector-coordinate
// map (Gray code + 4-step and 3-step fringes, camera noise) decodes to that
// map; through vtkPhaseShiftReader from PNG files too; the fringe residual is
// the second harmonic's share; bad stacks fail with the file named.
#include "ArticulateAcquisitionTestStack.h"
#include "ArticulateTestCheck.h"
#include "StructuredLightDecoding.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPhaseShiftReader.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sys/stat.h>

using namespace articulate_test;


int TestPhaseShiftDecoding(int, char*[])
{
  int failures = 0;
  const int width = 96, height = 64;
  // A tilted, slightly curved surface: the projector sees it stretched.
  std::vector<double> trueX(static_cast<std::size_t>(width) * height), trueY(trueX.size());
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      trueX[static_cast<std::size_t>(j) * width + i] = 20.0 + 7.3 * i + 0.9 * j + 0.01 * i * j;
      trueY[static_cast<std::size_t>(j) * width + i] = 15.0 + 0.4 * i + 6.1 * j;
    }
  }
  for (double noise : { 0.0, 2.0 })
  {
    const Stack s = Render(trueX, trueY, noise, 7);
    articulate::PatternDescription d;
    d.ProjectorSize[0] = 1024;
    d.ProjectorSize[1] = 512;
    d.GrayCell[0] = d.GrayCell[1] = 32.0;
    d.Images = s.Images;
    const auto decoded = articulate::DecodeStack(d, s.Pixels, width, height);
    double worst[2] = { 0, 0 }, rms[2] = { 0, 0 };
    int valid = 0, within[2] = { 0, 0 };
    const double bound = noise == 0 ? 0.05 : 0.5;
    for (std::size_t k = 0; k < trueX.size(); ++k)
    {
      if (!decoded.Valid[0][k] || !decoded.Valid[1][k])
      {
        continue;
      }
      ++valid;
      const double ex = decoded.Coordinate[0][k] - trueX[k], ey = decoded.Coordinate[1][k] - trueY[k];
      within[0] += std::abs(ex) < bound;
      within[1] += std::abs(ey) < 4 * bound;
      if (std::abs(ex) >= bound || std::abs(ey) >= 4 * bound)
      {
        continue; // a fringe order off by one cell: counted, not in the RMS
      }
      worst[0] = std::max(worst[0], std::abs(ex));
      worst[1] = std::max(worst[1], std::abs(ey));
      rms[0] += ex * ex;
      rms[1] += ey * ey;
    }
    std::printf("noise %.0f: %d valid; x %.2f %% within %.2f px (rms %.4f), y %.2f %% within %.2f px (rms %.4f)\n",
      noise, valid, 100.0 * within[0] / valid, bound, std::sqrt(rms[0] / within[0]), 100.0 * within[1] / valid,
      4 * bound, std::sqrt(rms[1] / within[1]));
    // Without noise only 8-bit quantization is left; with noise sigma 2 grey
    // levels on fringes of amplitude 80, the period-8 set refines x to well
    // under a pixel. Where the fringes wrap exactly at a Gray cell's edge
    // (OpenCV's pattern order, and this stack's), a pixel within a hundredth
    // of a pixel of the edge may get the next fringe order: a whole cell off.
    // Those are a few per mille of the pixels, no more.
    ARTICULATE_CHECK(failures, valid > 0.95 * width * height && within[0] > 0.99 * valid && within[1] > 0.99 * valid,
      "noise " << noise << ": " << within[0] << ", " << within[1] << " of " << valid << " within bounds");
  }

  // The fringe residual: the second harmonic over the fringe, exactly, for
  // sets of 4 and 6 evenly spaced shifts (at 4, the Nyquist rate, only its
  // cosine exists); none for 3 shifts. Each pixel its own share C / B.
  for (int steps : { 3, 4, 6 })
  {
    const int n = 64;
    const double amplitude = 60.0;
    articulate::PatternDescription d;
    d.ProjectorSize[0] = 1024;
    d.ProjectorSize[1] = 1;
    std::vector<std::vector<float>> images;
    for (int q = 0; q < steps; ++q)
    {
      articulate::PatternImage image;
      image.Kind = articulate::PatternImage::Sinusoid;
      image.Axis = 0;
      image.Period = 1024.0;
      image.Shift = 2.0 * M_PI * q / steps;
      d.Images.push_back(image);
      std::vector<float> pixels(n);
      for (int k = 0; k < n; ++k)
      {
        const double share = k / static_cast<double>(n); // C / B, 0 to 0.98
        const double phase = 2.0 * M_PI * (16.0 * k + 3.0) / 1024.0;
        const double psi = steps == 4 ? 0.0 : 0.7 + 0.05 * k;
        pixels[static_cast<std::size_t>(k)] = static_cast<float>(120.0 + amplitude * std::cos(phase + image.Shift) +
          share * amplitude * std::cos(2.0 * image.Shift + psi));
      }
      images.push_back(pixels);
    }
    const auto decoded = articulate::DecodeStack(d, images, n, 1);
    if (steps == 3)
    {
      ARTICULATE_CHECK(failures, decoded.FringeResidual[0].empty(), "3 steps gave a fringe residual");
      continue;
    }
    double worst = decoded.FringeResidual[0].size() == static_cast<std::size_t>(n) ? 0.0 : 1e9;
    for (int k = 0; k < n && worst < 1e9; ++k)
    {
      worst = std::max(worst, std::abs(decoded.FringeResidual[0][static_cast<std::size_t>(k)] - k / static_cast<double>(n)));
    }
    ARTICULATE_CHECK(failures, worst < 1e-4, steps << " steps: the fringe residual is " << worst << " off C / B");
  }

  // Through PNG files and the reader.
  const Stack s = Render(trueX, trueY, 1.0, 9);
  const std::string folder = articulate_test::Output("stack");
  WriteStack(s, folder, width, height);
  vtkNew<vtkPhaseShiftReader> reader;
  reader->SetDescriptionFileName((folder + "/patterns.json").c_str());
  reader->Update();
  ARTICULATE_CHECK(failures, std::string(reader->GetErrorMessage()).empty(), reader->GetErrorMessage());
  vtkDataArray* x = reader->GetOutput()->GetPointData()->GetArray("ProjectorX");
  vtkDataArray* valid = reader->GetOutput()->GetPointData()->GetArray("Valid");
  int count = 0, close = 0;
  for (vtkIdType k = 0; x && valid && k < x->GetNumberOfTuples(); ++k)
  {
    if (valid->GetTuple1(k))
    {
      // Written from VTK images and read back by VTK: the same pixel order.
      close += std::abs(x->GetTuple1(k) - trueX[static_cast<std::size_t>(k)]) < 0.3;
      ++count;
    }
  }
  ARTICULATE_CHECK(failures, count > 0.95 * width * height && close > 0.99 * count, close << " of " << count << " within 0.3 px");
  // The reader's FringeResidual: the camera's noise alone on this still
  // stack, 1 grey level on fringes of amplitude 80 (about 0.005).
  vtkDataArray* residual = reader->GetOutput()->GetPointData()->GetArray("FringeResidual");
  std::vector<double> residuals;
  for (vtkIdType k = 0; residual && valid && k < residual->GetNumberOfTuples(); ++k)
  {
    if (valid->GetTuple1(k))
    {
      residuals.push_back(residual->GetTuple1(k));
    }
  }
  std::sort(residuals.begin(), residuals.end());
  const double medianResidual = residuals.empty() ? 1.0 : residuals[residuals.size() / 2];
  ARTICULATE_CHECK(failures, residual && medianResidual > 0.001 && medianResidual < 0.03,
    "the reader's median fringe residual on a still stack is " << medianResidual);

  // Bad stacks: a missing image, one of another size; a description whose
  // Gray cell has no fringe set of its period.
  vtkObject::GlobalWarningDisplayOff();
  std::remove((folder + "/img03.png").c_str());
  reader->Modified();
  reader->Update();
  ARTICULATE_CHECK(failures, std::string(reader->GetErrorMessage()).find("img03.png: cannot open the image") != std::string::npos,
    reader->GetErrorMessage());
  WritePNG(folder + "/img03.png", std::vector<float>(32 * 16, 0.0f), 32, 16);
  reader->Modified();
  reader->Update();
  ARTICULATE_CHECK(failures, std::string(reader->GetErrorMessage()).find("img03.png: 32x16, the stack's images are 96x64") != std::string::npos,
    reader->GetErrorMessage());
  std::string mismatched = DescriptionOf(s);
  mismatched.replace(mismatched.find("\"x\": 32"), 7, "\"x\": 64");
  std::ofstream(folder + "/mismatched.json") << mismatched;
  WritePNG(folder + "/img03.png", s.Pixels[3], width, height);
  reader->SetDescriptionFileName((folder + "/mismatched.json").c_str());
  reader->Update();
  ARTICULATE_CHECK(failures, std::string(reader->GetErrorMessage()).find("the Gray code of x has cells of 64") != std::string::npos,
    reader->GetErrorMessage());

  // An extra image named like the stack's (decoded, and said); black and saturated stacks; a
  // 16-bit image among 8-bit ones.
  reader->SetDescriptionFileName((folder + "/patterns.json").c_str());
  WritePNG(folder + "/img99.png", s.Pixels[0], width, height);
  reader->Update();
  // (The description may take a subset of a folder: decoded, and said.)
  ARTICULATE_CHECK(failures, *reader->GetErrorMessage() == '\0' &&
      std::string(reader->GetUnlistedImages()).find("1 image named like the stack's but not in its description (img99.png); decoding the") != std::string::npos,
    reader->GetErrorMessage() << " / " << reader->GetUnlistedImages());
  std::remove((folder + "/img99.png").c_str());
  for (float level : { 0.0f, 255.0f })
  {
    const std::string flat = articulate_test::Output(level == 0 ? "stack-black" : "stack-saturated");
    Stack constant = s;
    for (auto& image : constant.Pixels)
    {
      std::fill(image.begin(), image.end(), level);
    }
    WriteStack(constant, flat, width, height);
    reader->SetDescriptionFileName((flat + "/patterns.json").c_str());
    reader->Update();
    ARTICULATE_CHECK(failures, std::string(reader->GetErrorMessage()).find("img00.png: no pixel of the stack decodes") != std::string::npos,
      reader->GetErrorMessage());
  }
  {
    vtkNew<vtkImageData> deep;
    deep->SetDimensions(width, height, 1);
    vtkNew<vtkUnsignedShortArray> values;
    values->SetNumberOfTuples(width * height);
    for (vtkIdType k = 0; k < width * height; ++k)
    {
      values->SetValue(k, static_cast<unsigned short>(s.Pixels[5][static_cast<std::size_t>(k)] * 257));
    }
    deep->GetPointData()->SetScalars(values);
    vtkNew<vtkPNGWriter> png;
    png->SetInputData(deep);
    png->SetFileName((folder + "/img05.png").c_str());
    png->Write();
    reader->SetDescriptionFileName((folder + "/patterns.json").c_str());
    reader->Update();
    ARTICULATE_CHECK(failures, std::string(reader->GetErrorMessage()).find("img05.png: 16-bit, the stack's images are 8-bit") != std::string::npos,
      reader->GetErrorMessage());
  }
  vtkObject::GlobalWarningDisplayOn();
  // Gray code alone (no fringes): each pixel the middle of its 32 px cell,
  // with the inverses; without them, compared with white and black images;
  // with neither, refused by name.
  {
    const Stack s = Render(trueX, trueY, 2.0, 11);
    articulate::PatternDescription d;
    d.ProjectorSize[0] = 1024;
    d.ProjectorSize[1] = 512;
    d.GrayCell[0] = d.GrayCell[1] = 32.0;
    std::vector<std::vector<float>> pixels, plain;
    articulate::PatternDescription noInverse = d;
    for (std::size_t i = 0; i < s.Images.size(); ++i)
    {
      if (s.Images[i].Kind == articulate::PatternImage::Gray && s.Images[i].Axis == 0)
      {
        d.Images.push_back(s.Images[i]);
        pixels.push_back(s.Pixels[i]);
        if (!s.Images[i].Inverse)
        {
          noInverse.Images.push_back(s.Images[i]);
          plain.push_back(s.Pixels[i]);
        }
      }
    }
    auto cellsRight = [&](const articulate::DecodedStack& g) {
      int right = 0, valid = 0;
      for (std::size_t k = 0; k < trueX.size(); ++k)
      {
        valid += g.Valid[0][k];
        right += g.Valid[0][k] && std::abs(g.Coordinate[0][k] - trueX[k]) <= 16.0;
      }
      return std::make_pair(right, valid);
    };
    const auto both = cellsRight(articulate::DecodeStack(d, pixels, width, height));
    ARTICULATE_CHECK(failures, both.second > 0.99 * trueX.size() && both.first > 0.99 * both.second,
      "Gray code alone: " << both.first << " of " << both.second << " in their cell");
    try
    {
      articulate::DecodeStack(noInverse, plain, width, height);
      ARTICULATE_CHECK(failures, false, "Gray bits without inverse, white or black accepted");
    }
    catch (const std::runtime_error& e)
    {
      ARTICULATE_CHECK(failures, std::string(e.what()).find("neither its inverse nor white and black") != std::string::npos,
        e.what());
    }
    for (auto kind : { articulate::PatternImage::White, articulate::PatternImage::Black })
    {
      articulate::PatternImage p;
      p.Kind = kind;
      noInverse.Images.push_back(p);
      plain.emplace_back(trueX.size(), kind == articulate::PatternImage::White ? 200.0f : 40.0f);
    }
    const auto whiteBlack = cellsRight(articulate::DecodeStack(noInverse, plain, width, height));
    ARTICULATE_CHECK(failures, whiteBlack.second > 0.99 * trueX.size() && whiteBlack.first > 0.99 * whiteBlack.second,
      "Gray code against white and black: " << whiteBlack.first << " of " << whiteBlack.second << " in their cell");
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
