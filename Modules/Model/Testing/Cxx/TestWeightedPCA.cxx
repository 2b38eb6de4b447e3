// The weighted PCA kernel (thesis 8.4.1, Eqs 8.11-8.15) on synthetic shape
// vectors whose structure is known: plain PCA against Eigen's SVD, exact
// reconstruction with every component, coefficients of vectors in the span,
// the Gram and randomized paths against each other, the region keeping an
// independent "blink" out of the components, and the inputs that cannot
// give a model.
#include "ArticulateTestCheck.h"
#include "WeightedPCA.h"

#include <random>
#include <stdexcept>

namespace
{
// m vectors of n vertices: a mean, `modes` mouth modes with decaying
// amplitudes (moving the first `mouth` vertices, with a correlated smaller
// motion of the rest: the cheeks follow the jaw), a large independent blink
// on the last `eye` vertices, and a little noise.
Eigen::MatrixXd MakeShapes(int m, int n, int mouth, int eye, int modes, unsigned seed, double blink = 5.0)
{
  std::mt19937 random(seed);
  std::normal_distribution<double> gaussian;
  const int d = 3 * n;
  Eigen::VectorXd mean(d);
  for (int i = 0; i < d; ++i)
  {
    mean(i) = 100.0 * std::sin(0.37 * i);
  }
  Eigen::MatrixXd modeVectors = Eigen::MatrixXd::Zero(d, modes);
  for (int k = 0; k < modes; ++k)
  {
    for (int v = 0; v < n - eye; ++v)
    {
      const double scale = v < mouth ? 1.0 : 0.2;
      for (int c = 0; c < 3; ++c)
      {
        modeVectors(3 * v + c, k) = scale * gaussian(random);
      }
    }
  }
  Eigen::VectorXd blinkVector = Eigen::VectorXd::Zero(d);
  for (int v = n - eye; v < n; ++v)
  {
    blinkVector(3 * v + 1) = 1.0;
  }
  Eigen::MatrixXd shapes(d, m);
  for (int j = 0; j < m; ++j)
  {
    shapes.col(j) = mean;
    for (int k = 0; k < modes; ++k)
    {
      shapes.col(j) += modeVectors.col(k) * gaussian(random) * 3.0 / (1.0 + k);
    }
    shapes.col(j) += blinkVector * (j % 7 == 0 ? blink : 0.0);
    for (int i = 0; i < d; ++i)
    {
      shapes(i, j) += 0.01 * gaussian(random);
    }
  }
  return shapes;
}

double EnergyShare(const Eigen::MatrixXd& components, int firstVertex, int count)
{
  double inside = 0.0;
  for (Eigen::Index k = 0; k < components.cols(); ++k)
  {
    const double total = components.col(k).squaredNorm();
    inside += components.col(k).segment(3 * firstVertex, 3 * count).squaredNorm() / total;
  }
  return inside / components.cols();
}
} // namespace

int TestWeightedPCA(int, char*[])
{
  int failures = 0;
  using articulate::WeightedPCAOptions;
  const int m = 60, n = 200, mouth = 80, eye = 30;
  const Eigen::MatrixXd shapes = MakeShapes(m, n, mouth, eye, 12, 7);
  articulate::MatrixShapeSource source(shapes);

  // Plain PCA (the whole face, weight 1) against the SVD of the centred data.
  WeightedPCAOptions options;
  options.Components = 10;
  const auto plain = articulate::ComputeWeightedPCA(source, Eigen::VectorXd::Ones(n), options);
  const Eigen::MatrixXd centred = shapes.colwise() - shapes.rowwise().mean();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeThinU);
  double worstComponent = 0.0, worstVariance = 0.0;
  for (int k = 0; k < 10; ++k)
  {
    worstComponent = std::max(worstComponent, 1.0 - std::abs(plain.Components.col(k).dot(svd.matrixU().col(k))));
    worstVariance = std::max(worstVariance,
      std::abs(plain.Variances(k) - svd.singularValues()(k) * svd.singularValues()(k) / m) / plain.Variances(k));
  }
  ARTICULATE_CHECK(failures, worstComponent < 1e-9 && worstVariance < 1e-9,
    "plain PCA against the SVD: 1 - |cos| " << worstComponent << ", variance error " << worstVariance);
  ARTICULATE_CHECK(failures, (plain.Mean - shapes.rowwise().mean()).norm() < 1e-9, "the mean");
  const double total = centred.squaredNorm() / m;
  ARTICULATE_CHECK(failures, std::abs(plain.TotalVariance - total) < 1e-9 * total, "the total variance");

  // The weighted PCA on the mouth region (the first `mouth` vertices).
  Eigen::VectorXd region = Eigen::VectorXd::Zero(n);
  region.head(mouth).setOnes();
  const auto weighted = articulate::ComputeWeightedPCA(source, region, options);
  // Eq. 8.12: the reduced components are orthonormal; Eq. 8.13: the full ones
  // restricted to the region are the reduced ones.
  const Eigen::MatrixXd gram = weighted.ReducedComponents.transpose() * weighted.ReducedComponents;
  ARTICULATE_CHECK(failures, (gram - Eigen::MatrixXd::Identity(10, 10)).norm() < 1e-9, "u~ orthonormal: " << gram.norm());
  ARTICULATE_CHECK(failures, (weighted.Components.topRows(3 * mouth) - weighted.ReducedComponents).norm() < 1e-9,
    "u restricted to the region is u~");
  // The full components are not orthogonal, and they reach outside the region.
  const Eigen::MatrixXd fullGram = weighted.Components.transpose() * weighted.Components;
  ARTICULATE_CHECK(failures, (fullGram - Eigen::MatrixXd(fullGram.diagonal().asDiagonal())).norm() > 1e-6,
    "the whole-face components are not orthogonal");
  ARTICULATE_CHECK(failures, weighted.Components.middleRows(3 * mouth, 3 * (n - mouth - eye)).norm() > 0.05,
    "the components keep the correlation with the rest of the face");

  // Blink robustness: the blink (large, independent of the mouth) takes a
  // component of plain PCA; the weighted components hold only what the
  // sample's chance correlation with the mouth puts there (Eq. 8.13 keeps
  // correlations), which shrinks as the sample grows.
  const Eigen::MatrixXd long_ = MakeShapes(600, n, mouth, eye, 12, 8);
  articulate::MatrixShapeSource longSource(long_);
  const double plainEyes =
    EnergyShare(articulate::ComputeWeightedPCA(longSource, Eigen::VectorXd::Ones(n), options).Components, n - eye, eye);
  const double weightedEyes =
    EnergyShare(articulate::ComputeWeightedPCA(longSource, region, options).Components, n - eye, eye);
  ARTICULATE_CHECK(failures, plainEyes > 0.05 && weightedEyes < 0.05 * plainEyes,
    "energy in the eye region: plain " << plainEyes << ", weighted " << weightedEyes);

  // Eq. 8.15 with every component (m - 1) reconstructs every training frame.
  WeightedPCAOptions all;
  all.Components = m - 1;
  const auto complete = articulate::ComputeWeightedPCA(source, Eigen::VectorXd::Ones(n), all);
  double worstReconstruction = 0.0;
  for (int j = 0; j < m; ++j)
  {
    const Eigen::VectorXd s = shapes.col(j);
    worstReconstruction = std::max(worstReconstruction, (complete.Reconstruct(complete.Project(s)) - s).cwiseAbs().maxCoeff());
  }
  ARTICULATE_CHECK(failures, worstReconstruction < 1e-8, "training frames reconstructed to " << worstReconstruction << " mm");

  // Coefficients of a vector in the span are recovered (Eq. 8.14 inverts 8.15),
  // also for the weighted model: its u~ are orthonormal over the region.
  Eigen::VectorXd c(10);
  c << 3.0, -2.0, 1.5, 0.7, -0.4, 0.3, 0.2, -0.1, 0.05, 0.02;
  for (const auto* basis : { &plain, &weighted })
  {
    const Eigen::VectorXd s = basis->Mean + basis->Components * c;
    ARTICULATE_CHECK(failures, (basis->Project(s) - c).norm() < 1e-9, "coefficients recovered: " << basis->Project(s).transpose());
  }

  // Gram and randomized agree on a spectrum like the face's.
  WeightedPCAOptions randomized = options;
  randomized.Method = WeightedPCAOptions::SVDMethod::Randomized;
  const auto sketch = articulate::ComputeWeightedPCA(source, region, randomized);
  const double cosine = articulate::SmallestPrincipalCosine(weighted.Components.leftCols(8), sketch.Components.leftCols(8));
  const double varianceError = ((sketch.Variances - weighted.Variances).array() / weighted.Variances.array()).abs().head(8).maxCoeff();
  ARTICULATE_CHECK(failures, cosine > 0.99999 && varianceError < 1e-6,
    "randomized against Gram: smallest cosine " << cosine << ", variance error " << varianceError);
  randomized.Seed = 2;
  const auto again = articulate::ComputeWeightedPCA(source, region, randomized);
  ARTICULATE_CHECK(failures, articulate::SmallestPrincipalCosine(sketch.Components.leftCols(8), again.Components.leftCols(8)) > 0.99999,
    "another seed, the same subspace");

  // Streamed: the randomized SVD with the vectors read again on every pass
  // finds the same model as the held sketch of the same seed, holds no
  // vector (2q + 4 passes over the source: the mean, the sketch, q power
  // steps of two, B, Eq. 8.13), and is what Randomized turns into above its
  // memory limit.
  class CountingSource : public articulate::MatrixShapeSource
  {
  public:
    using MatrixShapeSource::MatrixShapeSource;
    void Read(Eigen::Index j, Eigen::Ref<Eigen::VectorXd> shape) override
    {
      ++this->Reads;
      MatrixShapeSource::Read(j, shape);
    }
    long Reads = 0;
  };
  CountingSource counted(shapes);
  WeightedPCAOptions streamedOptions = options;
  streamedOptions.Method = WeightedPCAOptions::SVDMethod::Streamed;
  const auto streamed = articulate::ComputeWeightedPCA(counted, region, streamedOptions);
  const double streamedCosine = articulate::SmallestPrincipalCosine(sketch.Components.leftCols(8), streamed.Components.leftCols(8));
  const double streamedVariance = ((streamed.Variances - sketch.Variances).array() / sketch.Variances.array()).abs().maxCoeff();
  const double streamedMean = (streamed.Mean - sketch.Mean).cwiseAbs().maxCoeff();
  const double streamedTotal = std::abs(streamed.TotalVariance - sketch.TotalVariance) / sketch.TotalVariance;
  ARTICULATE_CHECK(failures, streamed.Streamed && !sketch.Streamed && streamedCosine > 1.0 - 1e-9 &&
      streamedVariance < 1e-9 && streamedMean < 1e-9 && streamedTotal < 1e-9,
    "streamed against held: cosine " << streamedCosine << ", variances " << streamedVariance << ", mean " << streamedMean
                                     << ", total variance " << streamedTotal);
  ARTICULATE_CHECK(failures, counted.Reads == (2L * options.PowerIterations + 4) * m,
    "streamed read " << counted.Reads << " vectors, expected " << (2L * options.PowerIterations + 4) * m);
  const Eigen::VectorXd streamedProbe = shapes.col(3);
  ARTICULATE_CHECK(failures, (streamed.Project(streamedProbe) - sketch.Project(streamedProbe)).norm() < 1e-6,
    "streamed and held project a frame alike");
  WeightedPCAOptions limited = randomized;
  limited.Seed = options.Seed;
  limited.HeldMemoryLimit = 8.0 * static_cast<double>(sketch.RegionCoordinates.size()) * m - 1.0;
  const auto overLimit = articulate::ComputeWeightedPCA(source, region, limited);
  limited.HeldMemoryLimit += 2.0;
  const auto underLimit = articulate::ComputeWeightedPCA(source, region, limited);
  ARTICULATE_CHECK(failures, overLimit.Streamed && !underLimit.Streamed,
    "the memory limit streams a corpus one byte over it and holds one within it");

  // The cumulative variance grows to at most 1.
  const Eigen::VectorXd cumulative = complete.CumulativeVariance();
  ARTICULATE_CHECK(failures, std::abs(cumulative(m - 2) - 1.0) < 1e-9 && cumulative(0) > 0.1 && cumulative(0) < cumulative(5),
    "cumulative variance " << cumulative.head(3).transpose() << " ... " << cumulative(m - 2));

  // Inputs that cannot give a model: one clear reason each.
  auto fails = [&](const char* what, const std::string& expected, auto&& call) {
    try
    {
      call();
      ARTICULATE_CHECK(failures, false, what << ": no error");
    }
    catch (const std::runtime_error& e)
    {
      ARTICULATE_CHECK(failures, std::string(e.what()).find(expected) != std::string::npos, what << ": " << e.what());
    }
  };
  WeightedPCAOptions many;
  many.Components = m;
  fails("more components than frames", "60 training frames give at most 59 components", [&] {
    articulate::ComputeWeightedPCA(source, region, many);
  });
  fails("an empty region", "the region holds no vertex", [&] {
    articulate::ComputeWeightedPCA(source, Eigen::VectorXd::Zero(n), options);
  });
  fails("weights of another mesh", "200 vertices", [&] {
    articulate::ComputeWeightedPCA(source, Eigen::VectorXd::Ones(n - 1), options);
  });
  Eigen::MatrixXd broken = shapes;
  broken(5, 17) = std::nan("");
  articulate::MatrixShapeSource brokenSource(broken);
  fails("NaN", "training frame 17 has NaN", [&] { articulate::ComputeWeightedPCA(brokenSource, region, options); });
  const Eigen::MatrixXd flat = Eigen::MatrixXd::Ones(3 * n, 10);
  articulate::MatrixShapeSource flatSource(flat);
  WeightedPCAOptions few;
  few.Components = 3;
  fails("no variance", "do not vary", [&] { articulate::ComputeWeightedPCA(flatSource, region, few); });
  // Rank 2 data asked for 5 components.
  Eigen::MatrixXd low(3 * n, 10);
  for (int j = 0; j < 10; ++j)
  {
    low.col(j) = shapes.col(0) + (j % 3) * (shapes.col(1) - shapes.col(0)) + (j % 2) * (shapes.col(2) - shapes.col(0));
  }
  articulate::MatrixShapeSource lowSource(low);
  WeightedPCAOptions five;
  five.Components = 5;
  fails("rank 2", "span only 2 dimensions", [&] { articulate::ComputeWeightedPCA(lowSource, region, five); });
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
