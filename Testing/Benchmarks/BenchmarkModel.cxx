// The Model benchmark's scale part (issue: 17,142 frames, the thesis's corpus
// size, of a ~30k-vertex mesh, D ~ 90k): the weighted PCA's time and peak
// memory on 2 cores with the randomized SVD, the agreement of its principal
// subspace with the exact (Gram) one on a subset, the Gram path's time on that
// subset, and the projection's speed (Eq. 8.14). The vectors are synthetic,
// made on the fly, 256 at a time (a mean, decaying modes over the mouth with
// a correlated echo on the rest of the face, noise) so that little but the
// kernel's own storage is in memory. The peer (scikit-learn's randomized PCA
// on the same sizes) runs in peer_sklearn_pca.py in the same run.
//
//   ArticulateModelBenchmark FRAMES VERTICES [SUBSET]
#include "WeightedPCA.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include <sys/resource.h>

namespace
{
constexpr int Modes = 60;          // articulation modes of the synthetic face (more than the 50 kept)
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
    // Made a block at a time (the kernel reads in order): one product of the
    // modes with a block of coefficients, its rows shared among threads.
    if (j < this->BlockStart || j >= this->BlockStart + this->Block.cols())
    {
      this->MakeBlock(j - j % BlockSize);
    }
    shape = this->Block.col(j - this->BlockStart);
  }
  Eigen::VectorXd Region() const
  {
    Eigen::VectorXd w = Eigen::VectorXd::Zero(this->Vertices);
    w.head(static_cast<Eigen::Index>(MouthShare * this->Vertices)).setOnes();
    return w;
  }

private:
  static constexpr Eigen::Index BlockSize = 256;

  void MakeBlock(Eigen::Index first)
  {
    const Eigen::Index count = std::min(BlockSize, this->Frames - first);
    Eigen::MatrixXd c(Modes, count);
    for (Eigen::Index j = 0; j < count; ++j)
    {
      std::mt19937 random(static_cast<unsigned>(first + j) * 2654435761u);
      std::normal_distribution<double> gaussian;
      for (int k = 0; k < Modes; ++k)
      {
        c(k, j) = 300.0 * gaussian(random) / std::pow(1.0 + k, 1.5); // a decaying spectrum, like the face's
      }
    }
    this->Block.resize(this->Mean.size(), count);
    vtkSMPTools::For(0, this->Mean.size(), 4096, [&](Eigen::Index begin, Eigen::Index end) {
      this->Block.middleRows(begin, end - begin).noalias() = this->ModeVectors.middleRows(begin, end - begin) * c;
      this->Block.middleRows(begin, end - begin).colwise() += this->Mean.segment(begin, end - begin);
    });
    // Noise from the table, from a per-frame offset, wrapping around.
    for (Eigen::Index j = 0; j < count; ++j)
    {
      Eigen::Index i = 0;
      std::size_t at = (static_cast<std::size_t>(first + j) * 7919u) % NoiseTable;
      while (i < this->Block.rows())
      {
        const Eigen::Index run = std::min<Eigen::Index>(this->Block.rows() - i, static_cast<Eigen::Index>(NoiseTable - at));
        this->Block.col(j).segment(i, run) += Eigen::Map<const Eigen::VectorXd>(this->Noise.data() + at, run);
        i += run;
        at = 0;
      }
    }
    this->BlockStart = first;
  }

  Eigen::MatrixXd Block;
  Eigen::Index BlockStart = -1;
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
  if (argc > 4 && std::string(argv[4]) == "streamed")
  {
    // The whole corpus with the vectors streamed (never held): its time and
    // peak memory first (nothing else held yet), then its agreement with the
    // exact SVD on the subset.
    SyntheticFaces all(frames, vertices);
    options.Method = articulate::WeightedPCAOptions::SVDMethod::Streamed;
    auto start = std::chrono::steady_clock::now();
    const auto streamed = articulate::ComputeWeightedPCA(all, all.Region(), options);
    const double seconds = Seconds(start);
    const double peak = PeakGigabytes();
    SyntheticFaces few(subset, vertices);
    const auto fewStreamed = articulate::ComputeWeightedPCA(few, few.Region(), options);
    options.Method = articulate::WeightedPCAOptions::SVDMethod::Gram;
    const auto exact = articulate::ComputeWeightedPCA(few, few.Region(), options);
    std::printf("corpus streamed: %ld frames x %ld vertices (region %ld coordinates, %.2f GB if held), 50 components: "
                "%.1f s (%d passes over the source), peak memory %.2f GB; on the %ld-frame subset, smallest principal "
                "cosine against the exact SVD of the first 10 / 50 components %.6f / %.6f\n",
      static_cast<long>(frames), static_cast<long>(vertices), static_cast<long>(streamed.RegionCoordinates.size()),
      8e-9 * static_cast<double>(streamed.RegionCoordinates.size()) * frames, seconds, 2 * options.PowerIterations + 4, peak,
      static_cast<long>(subset), articulate::SmallestPrincipalCosine(exact.Components.leftCols(10), fewStreamed.Components.leftCols(10)),
      articulate::SmallestPrincipalCosine(exact.Components, fewStreamed.Components));
    return 0;
  }

  // The exact path and the randomized one on the subset: agreement and time.
  SyntheticFaces few(subset, vertices);
  Eigen::VectorXd scratch(3 * vertices);
  auto start = std::chrono::steady_clock::now();
  for (Eigen::Index j = 0; j < subset; ++j)
  {
    few.Read(j, scratch);
  }
  const double subsetSource = 2 * Seconds(start);
  start = std::chrono::steady_clock::now();
  options.Method = articulate::WeightedPCAOptions::SVDMethod::Gram;
  const auto exact = articulate::ComputeWeightedPCA(few, few.Region(), options);
  const double gramSeconds = Seconds(start);
  start = std::chrono::steady_clock::now();
  options.Method = articulate::WeightedPCAOptions::SVDMethod::Randomized;
  const auto sketch = articulate::ComputeWeightedPCA(few, few.Region(), options);
  const double sketchSeconds = Seconds(start);
  std::printf("subset: %ld frames x %ld vertices: Gram %.1f s, randomized %.1f s (each with %.1f s making the vectors); "
              "smallest principal cosine of the first 10 / 40 / 50 components' subspaces %.6f / %.6f / %.6f (goal >= 0.999)\n",
    static_cast<long>(subset), static_cast<long>(vertices), gramSeconds, sketchSeconds, subsetSource,
    articulate::SmallestPrincipalCosine(exact.Components.leftCols(10), sketch.Components.leftCols(10)),
    articulate::SmallestPrincipalCosine(exact.Components.leftCols(40), sketch.Components.leftCols(40)),
    articulate::SmallestPrincipalCosine(exact.Components, sketch.Components));

  // The whole corpus, randomized. The kernel reads every vector twice; the
  // synthetic source's own time for one pass is measured apart.
  SyntheticFaces all(frames, vertices);
  start = std::chrono::steady_clock::now();
  for (Eigen::Index j = 0; j < frames; ++j)
  {
    all.Read(j, scratch);
  }
  const double sourceSeconds = Seconds(start);
  start = std::chrono::steady_clock::now();
  // The kernel's progress marks its steps: 0.45 after the first pass, 0.55
  // after the SVD of the region's data (what the peer computes).
  double firstPass = 0.0, svdDone = 0.0;
  options.Progress = [&](double f) {
    firstPass = f >= 0.45 && firstPass == 0.0 ? Seconds(start) : firstPass;
    svdDone = f >= 0.55 && svdDone == 0.0 ? Seconds(start) : svdDone;
  };
  const auto model = articulate::ComputeWeightedPCA(all, all.Region(), options);
  const double modelSeconds = Seconds(start);
  options.Progress = nullptr;
  std::printf("corpus: %ld frames x %ld vertices (D = %ld, region %ld coordinates), 50 components, randomized: "
              "%.1f s in all (goal <= 120 s), of which %.1f s making the synthetic vectors (2 passes); peak memory "
              "%.2f GB (goal <= 8)\n",
    static_cast<long>(frames), static_cast<long>(vertices), static_cast<long>(3 * vertices),
    static_cast<long>(model.RegionCoordinates.size()), modelSeconds, 2 * sourceSeconds, PeakGigabytes());
  std::printf("corpus steps: first pass %.1f s, the region's randomized SVD %.1f s (the peer's part), Eq. 8.13's "
              "second pass %.1f s\n", firstPass, svdDone - firstPass, modelSeconds - svdDone);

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
