// Test fixtures shared by the tests of Model, Export and Views: a mouth of
// two lips whose one component opens them, a trajectory that closes them
// for a while (a bilabial closure), and a tone as its audio. Header-only,
// for tests that link Articulate::Model.
#ifndef ArticulateTestMouth_h
#define ArticulateTestMouth_h

#include "ArticulateArrayNames.h"
#include "MorphableModel.h"
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkModelReconstruction.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkTrivialProducer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace articulate_test
{
using namespace articulate;

constexpr double Closure = 0.8; // s: the lips meet, the tone starts
constexpr double Release = 1.2; // s
constexpr double Length = 2.0;  // s
constexpr int AudioRate = 16000;

/// Two lips (quad strips) 4 mm apart; component 1 opens them (upper up, lower down).
inline vtkSmartPointer<vtkPolyData> LipModel(WeightedPCABasis& basis)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> quads;
  constexpr int Columns = 31, Rows = 10;
  for (int lip = 0; lip < 2; ++lip)
  {
    const vtkIdType first = points->GetNumberOfPoints();
    for (int r = 0; r < Rows; ++r)
    {
      for (int c = 0; c < Columns; ++c)
      {
        const double y = lip == 0 ? -2.0 - 2.0 * r : 2.0 + 2.0 * r;
        points->InsertNextPoint(-30.0 + 2.0 * c, y, 300.0);
      }
    }
    for (int r = 0; r + 1 < Rows; ++r)
    {
      for (int c = 0; c + 1 < Columns; ++c)
      {
        const vtkIdType q[4] = { first + r * Columns + c, first + r * Columns + c + 1,
          first + (r + 1) * Columns + c + 1, first + (r + 1) * Columns + c };
        quads->InsertNextCell(4, q);
      }
    }
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(quads);
  const vtkIdType n = points->GetNumberOfPoints();
  basis.Mean.resize(3 * n);
  basis.Components = Eigen::MatrixXd::Zero(3 * n, 1);
  for (vtkIdType v = 0; v < n; ++v)
  {
    double p[3];
    points->GetPoint(v, p);
    basis.Mean.segment<3>(3 * v) << p[0], p[1], p[2];
    basis.Components(3 * v + 1, 0) = (p[1] < 0 ? -1.0 : 1.0) / std::sqrt(static_cast<double>(n));
  }
  basis.VertexWeights = Eigen::VectorXd::Ones(n);
  basis.Variances = Eigen::VectorXd::Constant(1, 100.0);
  basis.SingularValues = Eigen::VectorXd::Constant(1, 100.0);
  basis.TotalVariance = 100.0;
  basis.NumberOfSamples = 10;
  basis.UpdateReducedComponents();
  auto model = vtkSmartPointer<vtkPolyData>::New();
  BasisToPolyData(basis, std::vector<double>(n, 230.0), {}, mesh, model);
  return model;
}

/// 100 Hz: open (gap 20 mm) but closed (gap 0) from Closure to Release.
inline vtkSmartPointer<vtkTable> Trajectory(vtkIdType vertices)
{
  auto table = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkDoubleArray> time, a1;
  time->SetName(names::Time);
  a1->SetName("a1");
  const double perMillimetre = std::sqrt(static_cast<double>(vertices));
  for (int i = 0; i < static_cast<int>(Length * 100); ++i)
  {
    const double t = i / 100.0;
    const bool closed = t >= Closure - 1e-9 && t < Release - 1e-9;
    time->InsertNextValue(t);
    a1->InsertNextValue((closed ? -2.0 : 8.0) * perMillimetre);
  }
  table->AddColumn(time);
  table->AddColumn(a1);
  return table;
}

/// 16-bit mono WAV: silence, a 1 kHz tone from `onset` for 0.4 s.
inline void WriteTone(const std::string& file, double length, double onset)
{
  const int samples = static_cast<int>(length * AudioRate);
  std::vector<std::int16_t> pcm(samples, 0);
  for (int i = static_cast<int>(onset * AudioRate); i < std::min(samples, static_cast<int>((onset + 0.4) * AudioRate)); ++i)
  {
    pcm[i] = static_cast<std::int16_t>(12000 * std::sin(2 * M_PI * 1000.0 * i / AudioRate));
  }
  std::ofstream out(file, std::ios::binary);
  auto word = [&out](std::uint32_t v, int bytes) { out.write(reinterpret_cast<const char*>(&v), bytes); };
  out << "RIFF";
  word(36 + 2 * samples, 4);
  out << "WAVEfmt ";
  word(16, 4), word(1, 2), word(1, 2), word(AudioRate, 4), word(2 * AudioRate, 4), word(2, 2), word(16, 2);
  out << "data";
  word(2 * samples, 4);
  out.write(reinterpret_cast<const char*>(pcm.data()), 2 * samples);
}

/// The lip model and its closing trajectory as pipeline sources, and the faces they reconstruct.
struct MouthAnimation
{
  WeightedPCABasis Basis;
  vtkSmartPointer<vtkPolyData> Model;
  vtkNew<vtkTrivialProducer> ModelSource;
  vtkNew<vtkTrivialProducer> TrajectorySource;
  vtkNew<vtkModelReconstruction> Faces;

  MouthAnimation()
  {
    this->Model = LipModel(this->Basis);
    this->ModelSource->SetOutput(this->Model);
    this->TrajectorySource->SetOutput(Trajectory(this->Model->GetNumberOfPoints()));
    this->Faces->SetModelConnection(this->ModelSource->GetOutputPort());
    this->Faces->SetCoefficientsConnection(this->TrajectorySource->GetOutputPort());
  }
};
} // namespace articulate_test

#endif
