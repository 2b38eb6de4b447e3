// The Model benchmark's scale part (issue: 17,142 frames, the thesis's corpus
// size, of a ~30k-vertex mesh, D ~ 90k): the weighted PCA's time and peak
// memory on 2 cores with the randomized SVD, the agreement of its principal
// subspace with the exact (Gram) one on a subset, the Gram path's time on that
// subset, and the projection's speed (Eq. 8.14). The vectors are synthetic,
// made on the fly (a mean, decaying modes over the mouth with a correlated
// echo on the rest of the face, a blink, noise) so that nothing but the
// kernel's own storage is in memory. The peer (scikit-learn's randomized PCA
// on the same sizes) runs in peer_sklearn_pca.py in the same run.
//
//   ArticulateModelBenchmark FRAMES VERTICES [SUBSET]
#include "WeightedPCA.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include <sys/resource.h>

namespace
{
constexpr int Modes = 40;          // articulation modes of the synthetic face
constexpr double MouthShare = 1.0 / 3.0; // the region's share of the vertices (the thesis's mouth)
constexpr int NoiseTable = 1 << 20; // noise values reused with a per-frame offset

class SyntheticFaces : public articulate::ShapeVectorSource
{
public:
  SyntheticFaces(Eigen::Index frames, Eigen::Index vertices)
    : Frames(frames)
    , Vertices(vertices)
  {
    std::mt19937 random(11);
    std::normal_distribution<double> gaussian;
    const Eigen::Index d = 3 * vertices;
    this->Mean.resize(d);
    for (Eigen::Index i = 0; i < d; ++i)
    {
      this->Mean(i) = 100.0 * std::sin(0.001 * i);
    }
    const Eigen::Index mouth = static_cast<Eigen::Index>(MouthShare * vertices);
    this->ModeVectors.resize(d, Modes);
    for (Eigen::Index i = 0; i < d; ++i)
    {
      const double echo = i < 3 * mouth ? 1.0 : 0.1;
      for (int k = 0; k < Modes; ++k)
      {
        this->ModeVectors(i, k) = echo * gaussian(random) / std::sqrt(static_cast<double>(d));
      }
    }
    this->Noise.resize(NoiseTable);
    for (double& n : this->Noise)
    {
      n = 0.02 * gaussian(random);
    }
  }
  Eigen::Index GetNumberOfVectors() override { return this->Frames; }
  Eigen::Index GetDimension() override { return 3 * this->Vertices; }
  void Read(Eigen::Index j, Eigen::Ref<Eigen::VectorXd> shape) override
  {
    Eigen::VectorXd c(Modes);
    std::mt19937 random(static_cast<unsigned>(j) * 2654435761u);
    std::normal_distribution<double> gaussian;
    for (int k = 0; k < Modes; ++k)
    {
      c(k) = 300.0 * gaussian(random) / (1.0 + k); // ~ mm over the face
    }
    shape.noalias() = this->Mean + this->ModeVectors * c;
    const std::size_t offset = (static_cast<std::size_t>(j) * 7919u) % NoiseTable;
    for (Eigen::Index i = 0; i < shape.size(); ++i)
    {
      shape(i) += this->Noise[(offset + static_cast<std::size_t>(i)) % NoiseTable];
    }
  }
  Eigen::VectorXd Region() const
  {
    Eigen::VectorXd w = Eigen::VectorXd::Zero(this->Vertices);
    w.head(static_cast<Eigen::Index>(MouthShare * this->Vertices)).setOnes();
    return w;
  }

private:
  Eigen::Index Frames, Vertices;
  Eigen::VectorXd Mean;
  Eigen::MatrixXd ModeVectors;
  std::vector<double> Noise;
};

double Seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double PeakGigabytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1048576.0; // kB -> GB
}
} // namespace

int main(int argc, char* argv[])
{
  const Eigen::Index frames = argc > 1 ? std::atol(argv[1]) : 17142;
  const Eigen::Index vertices = argc > 2 ? std::atol(argv[2]) : 30000;
  const Eigen::Index subset = argc > 3 ? std::atol(argv[3]) : 2000;
  articulate::WeightedPCAOptions options;
  options.Components = 50;

  // The exact path and the randomized one on the subset: agreement and time.
  SyntheticFaces few(subset, vertices);
  auto start = std::chrono::steady_clock::now();
  options.Method = articulate::WeightedPCAOptions::SVDMethod::Gram;
  const auto exact = articulate::ComputeWeightedPCA(few, few.Region(), options);
  const double gramSeconds = Seconds(start);
  start = std::chrono::steady_clock::now();
  options.Method = articulate::WeightedPCAOptions::SVDMethod::Randomized;
  const auto sketch = articulate::ComputeWeightedPCA(few, few.Region(), options);
  const double sketchSeconds = Seconds(start);
  const double cosine = articulate::SmallestPrincipalCosine(exact.Components, sketch.Components);
  std::printf("subset: %ld frames x %ld vertices: Gram %.1f s, randomized %.1f s; smallest principal cosine of the "
              "50-component subspaces %.6f (goal >= 0.999)\n",
    static_cast<long>(subset), static_cast<long>(vertices), gramSeconds, sketchSeconds, cosine);

  // The whole corpus, randomized.
  SyntheticFaces all(frames, vertices);
  start = std::chrono::steady_clock::now();
  const auto model = articulate::ComputeWeightedPCA(all, all.Region(), options);
  const double modelSeconds = Seconds(start);
  std::printf("corpus: %ld frames x %ld vertices (D = %ld, region %ld coordinates), 50 components, randomized: "
              "%.1f s (goal <= 120 s), peak memory %.2f GB (goal <= 8)\n",
    static_cast<long>(frames), static_cast<long>(vertices), static_cast<long>(3 * vertices),
    static_cast<long>(model.RegionCoordinates.size()), modelSeconds, PeakGigabytes());

  // Projection (Eq. 8.14) of frames already in memory.
  const int projected = 2000;
  Eigen::VectorXd shape(3 * vertices);
  std::vector<Eigen::VectorXd> shapes;
  for (int j = 0; j < 20; ++j)
  {
    all.Read(j, shape);
    shapes.push_back(shape);
  }
  start = std::chrono::steady_clock::now();
  double sink = 0.0;
  for (int j = 0; j < projected; ++j)
  {
    sink += model.Project(shapes[static_cast<std::size_t>(j % 20)])(0);
  }
  const double projectSeconds = Seconds(start);
  std::printf("projection: %.0f frames/s (goal >= 1000), one core (checksum %.3g)\n", projected / projectSeconds, sink);
  std::printf("variance: the first 10 components hold %.1f %% of the region's, the first 50 %.1f %%\n",
    100.0 * model.CumulativeVariance()(9), 100.0 * model.CumulativeVariance()(49));
  return EXIT_SUCCESS;
}
