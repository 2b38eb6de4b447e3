// vtkAnalysisFigureWriter on a synthetic star whose drawing is known: three
// arms, viseme frames of two phonemes on two of them. The embedding figure
// shows the viseme frames in their phonemes' colours (and the frames in
// grey); the branch figure draws the visemes; the reduction figure draws the
// curve in black and the threshold used in red; a dimension the embedding
// lacks is refused. (Runs under Xvfb, as the test suite does.)
#include "ArticulateAlgorithmErrors.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateFigureFiles.h"
#include "ArticulateTestCheck.h"
#include "vtkAnalysisFigureWriter.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkVisemeStarAnalysis.h"

#include <cmath>
#include <cstdlib>
#include <iostream>

namespace
{
// Pixels within 60 grey levels of an RGB colour, per channel.
long CountColour(const std::string& file, const double colour[3])
{
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  long count = 0;
  for (int y = 0; y < dims[1]; ++y)
  {
    for (int x = 0; x < dims[0]; ++x)
    {
      bool near = image->GetNumberOfScalarComponents() >= 3;
      for (int c = 0; c < 3 && near; ++c)
      {
        near = std::abs(image->GetScalarComponentAsDouble(x, y, 0, c) - colour[c]) < 60.0;
      }
      count += near ? 1 : 0;
    }
  }
  return count;
}
} // namespace

int TestAnalysisFigures(int, char*[])
{
  if (!std::getenv("DISPLAY"))
  {
    std::cout << "Skipping: no X display (the suite runs under xvfb-run)\n";
    return articulate_test::SkipReturnCode;
  }
  int failures = 0;
  vtkNew<vtkTable> table;
  vtkNew<vtkDoubleArray> x, y, z;
  x->SetName("LLE01");
  y->SetName("LLE02");
  z->SetName("LLE03");
  vtkNew<vtkStringArray> phoneme;
  phoneme->SetName("Phoneme");
  vtkNew<vtkIntArray> viseme;
  viseme->SetName("IsViseme");
  for (int arm = 0; arm < 3; ++arm)
  {
    for (int i = 0; i < 80; ++i)
    {
      double p[3] = { 0, 0, 0 };
      p[arm] = (i + 1) / 80.0;
      x->InsertNextValue(p[0]);
      y->InsertNextValue(p[1]);
      z->InsertNextValue(p[2]);
      // Every 4th frame of arm 0 a W, of arm 1 an IY.
      const bool isViseme = arm < 2 && i % 4 == 0;
      phoneme->InsertNextValue(arm == 0 ? "W" : arm == 1 ? "IY" : "SIL");
      viseme->InsertNextValue(isViseme ? 1 : 0);
    }
  }
  table->AddColumn(x);
  table->AddColumn(y);
  table->AddColumn(z);
  table->AddColumn(phoneme);
  table->AddColumn(viseme);
  vtkNew<vtkVisemeStarAnalysis> star;
  star->SetInputData(table);

  vtkNew<vtkTable> curve;
  vtkNew<vtkDoubleArray> threshold, remaining;
  threshold->SetName("Threshold");
  remaining->SetName("Remaining");
  for (int i = 0; i < 20; ++i)
  {
    threshold->InsertNextValue(0.1 * i);
    remaining->InsertNextValue(1000.0 / (1.0 + i));
  }
  curve->AddColumn(threshold);
  curve->AddColumn(remaining);

  const std::string folder = articulate_test::Output("analysis-figures");
  articulate::RemoveDirectory(folder);
  articulate::MakeDirectories(folder);
  vtkNew<vtkAnalysisFigureWriter> figures;
  figures->SetInputConnection(star->GetOutputPort(2));
  figures->SetInputData(1, curve);
  figures->SetDirectory(folder.c_str());
  figures->SetThreshold(0.5);
  ARTICULATE_CHECK(failures, figures->Write(), "write: " << figures->GetErrorMessage());

  double w[3], iy[3];
  const auto cw = articulate::figures::CategoryColour(0); // W comes first among the visemes
  const auto ci = articulate::figures::CategoryColour(1);
  for (int c = 0; c < 3; ++c)
  {
    w[c] = 255.0 * cw[static_cast<std::size_t>(c)];
    iy[c] = 255.0 * ci[static_cast<std::size_t>(c)];
  }
  const double grey[3] = { 150, 150, 150 }, black[3] = { 0, 0, 0 }, red[3] = { 220, 0, 0 };
  const long embeddingW = CountColour(folder + "/embedding.png", w);
  const long embeddingIY = CountColour(folder + "/embedding.png", iy);
  ARTICULATE_CHECK(failures, embeddingW > 100 && embeddingIY > 100,
    "the viseme frames in their phonemes' colours: " << embeddingW << " W, " << embeddingIY << " IY pixels");
  ARTICULATE_CHECK(failures, CountColour(folder + "/embedding.png", grey) > 50, "the frames in grey");
  ARTICULATE_CHECK(failures, CountColour(folder + "/branches.png", w) > 20 && CountColour(folder + "/branches.png", iy) > 20,
    "the visemes on their branches");
  ARTICULATE_CHECK(failures, CountColour(folder + "/reduction.png", black) > 300, "the curve");
  ARTICULATE_CHECK(failures, CountColour(folder + "/reduction.png", red) > 100, "the threshold used");

  articulate::QuietMessages(figures); // the refusal below is expected
  figures->SetDimensions(1, 2, 5);
  ARTICULATE_CHECK(failures, !figures->Write() && std::string(figures->GetErrorMessage()).find("dimension 5") != std::string::npos,
    "a dimension the embedding lacks: " << figures->GetErrorMessage());
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
