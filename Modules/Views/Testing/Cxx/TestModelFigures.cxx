// vtkModelFigureWriter on a model whose first component is known: a face-like
// sheet whose frames bulge towards the viewer by different amounts. The
// components figure has the mean and, per component, +3 and -3 standard
// deviations; the bulge makes the +3 sigma and -3 sigma panels of the first
// component differ, while the mean panel lies between them. The variance
// curve is drawn. (Runs under Xvfb, as the test suite does.)
#include "ArticulateAtomicFile.h"
#include "ArticulateTestCheck.h"
#include "MorphableModel.h"
#include "vtkImageData.h"
#include "vtkModelFigureWriter.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPNGReader.h"
#include "vtkPolyData.h"
#include "vtkTriangleFilter.h"
#include "WeightedPCA.h"

#include <cmath>
#include <cstdlib>
#include <random>

namespace
{
// The mean absolute difference of two panels' grey values.
double PanelDifference(vtkImageData* image, int panelWidth, int panelHeight, int a[2], int b[2])
{
  double sum = 0.0;
  for (int y = 0; y < panelHeight; ++y)
  {
    for (int x = 0; x < panelWidth; ++x)
    {
      const double pa = image->GetScalarComponentAsDouble(a[0] * panelWidth + x, a[1] * panelHeight + y, 0, 0);
      const double pb = image->GetScalarComponentAsDouble(b[0] * panelWidth + x, b[1] * panelHeight + y, 0, 0);
      sum += std::abs(pa - pb);
    }
  }
  return sum / (panelWidth * panelHeight);
}
} // namespace

int TestModelFigures(int, char*[])
{
  int failures = 0;
  if (!std::getenv("DISPLAY"))
  {
    std::cout << "no X display: the figures are not drawn (run under xvfb-run)\n";
    return articulate_test::SkipReturnCode;
  }
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-60, -90, 300);
  plane->SetPoint1(60, -90, 300);
  plane->SetPoint2(-60, 90, 300);
  plane->SetResolution(30, 45);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(plane->GetOutputPort());
  triangles->Update();
  vtkPolyData* sheet = triangles->GetOutput();
  const Eigen::Index n = sheet->GetNumberOfPoints();
  const Eigen::VectorXd rest = articulate::ShapeVectorOf(sheet);
  // Frames: a bulge (the first mode) of random depth, a smaller tilt.
  std::mt19937 random(3);
  std::normal_distribution<double> gaussian;
  Eigen::MatrixXd shapes(3 * n, 40);
  for (int j = 0; j < 40; ++j)
  {
    const double bulge = 8.0 * gaussian(random), tilt = 2.0 * gaussian(random);
    shapes.col(j) = rest;
    for (Eigen::Index v = 0; v < n; ++v)
    {
      const double x = rest(3 * v), y = rest(3 * v + 1);
      shapes(3 * v + 2, j) += -bulge * std::exp(-(x * x + y * y) / 1500.0) + tilt * x / 60.0 + 0.01 * gaussian(random);
    }
  }
  articulate::MatrixShapeSource source(shapes);
  articulate::WeightedPCAOptions options;
  options.Components = 5;
  const auto basis = articulate::ComputeWeightedPCA(source, Eigen::VectorXd::Ones(n), options);
  vtkNew<vtkPolyData> model;
  articulate::BasisToPolyData(basis, {}, {}, sheet, model);

  const std::string folder = articulate_test::Output("figures");
  articulate::MakeDirectories(folder);
  vtkNew<vtkModelFigureWriter> figures;
  figures->SetInputData(model);
  figures->SetDirectory(folder.c_str());
  figures->SetNumberOfComponents(4);
  ARTICULATE_CHECK(failures, figures->Write(), figures->GetErrorMessage());

  vtkNew<vtkPNGReader> png;
  png->SetFileName((folder + "/components.png").c_str());
  png->Update();
  int* size = png->GetOutput()->GetDimensions();
  ARTICULATE_CHECK(failures, size[0] == 5 * 240 && size[1] == 600, "components.png is " << size[0] << "x" << size[1]);
  if (size[0] == 5 * 240 && size[1] == 600)
  {
    // Image rows are bottom-up in VTK: panel row 1 is the top (+3 sigma).
    int plus1[2] = { 1, 1 }, minus1[2] = { 1, 0 }, plus4[2] = { 4, 1 }, minus4[2] = { 4, 0 };
    int mean[2] = { 0, 0 };
    const double first = PanelDifference(png->GetOutput(), 240, 300, plus1, minus1);
    const double fourth = PanelDifference(png->GetOutput(), 240, 300, plus4, minus4);
    const double meanAgainstPlus = PanelDifference(png->GetOutput(), 240, 300, mean, plus1);
    ARTICULATE_CHECK(failures, first > 1.0 && first > fourth && meanAgainstPlus > 0.2,
      "panel differences: first component " << first << ", fourth " << fourth << ", mean against +3 sigma " << meanAgainstPlus);
  }
  vtkNew<vtkPNGReader> curve;
  curve->SetFileName((folder + "/variance.png").c_str());
  curve->Update();
  ARTICULATE_CHECK(failures, curve->GetOutput()->GetDimensions()[0] == 640 && curve->GetOutput()->GetDimensions()[1] == 400,
    "variance.png");
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
