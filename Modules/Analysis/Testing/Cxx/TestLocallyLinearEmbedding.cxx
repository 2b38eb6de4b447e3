// The LLE kernel (thesis 6.3, Eqs 6.3-6.4) on point sets whose manifold is
// known: a curve unrolls to its arc length, a bent sheet to its two
// parameters; the dense and shift-invert solvers agree; the embedding's
// constraints hold; weights reconstruct points of their neighbours' span;
// out-of-sample placement lands between the embedded neighbours; held poses
// (groups of points each other's nearest) and separate parts still unroll
// a curve; bad input gets a clear reason, duplicates no NaN.
#include "ArticulateTestCheck.h"
#include "LocallyLinearEmbedding.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

namespace
{
using articulate::lle::EigenSolver;
using articulate::lle::Parameters;

// A curve of constant speed in 10-D: (cos 0.7jt, sin 0.7jt), j = 1..5.
Eigen::VectorXd Curve(double t)
{
  Eigen::VectorXd point(10);
  for (int j = 1; j <= 5; ++j)
  {
    point(2 * j - 2) = std::cos(0.7 * j * t) / j;
    point(2 * j - 1) = std::sin(0.7 * j * t) / j;
  }
  return point;
}

// Spearman's rank correlation of two vectors.
double RankCorrelation(const Eigen::VectorXd& a, const Eigen::VectorXd& b)
{
  auto ranks = [](const Eigen::VectorXd& v) {
    std::vector<Eigen::Index> order(static_cast<std::size_t>(v.size()));
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](Eigen::Index i, Eigen::Index j) { return v(i) < v(j); });
    Eigen::VectorXd r(v.size());
    for (std::size_t i = 0; i < order.size(); ++i)
    {
      r(order[i]) = static_cast<double>(i);
    }
    return r;
  };
  const Eigen::VectorXd ra = ranks(a).array() - ranks(a).mean();
  const Eigen::VectorXd rb = ranks(b).array() - ranks(b).mean();
  return ra.dot(rb) / (ra.norm() * rb.norm());
}

// Share of the variance of `target` (columns) explained by an affine map of `source`.
double ExplainedShare(const Eigen::MatrixXd& source, const Eigen::MatrixXd& target)
{
  Eigen::MatrixXd design(source.rows(), source.cols() + 1);
  design << source, Eigen::VectorXd::Ones(source.rows());
  const Eigen::MatrixXd fit = design * design.colPivHouseholderQr().solve(target);
  const Eigen::MatrixXd centred = target.rowwise() - target.colwise().mean();
  return 1.0 - (target - fit).squaredNorm() / centred.squaredNorm();
}

// Smallest absolute cosine between matching columns after the best sign: two
// embeddings equal up to the eigenvectors' signs give 1.
double ColumnAgreement(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b)
{
  double worst = 1.0;
  for (Eigen::Index c = 0; c < a.cols(); ++c)
  {
    worst = std::min(worst, std::abs(a.col(c).dot(b.col(c))) / (a.col(c).norm() * b.col(c).norm()));
  }
  return worst;
}
} // namespace

int TestLocallyLinearEmbedding(int, char*[])
{
  int failures = 0;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);

  // A curve of constant speed in 10-D (jittered samples): a 1-D manifold.
  // (In fewer dimensions than k the neighbours reconstruct every point
  // exactly and M's null space holds the ambient coordinates too.)
  {
    const int m = 400;
    Eigen::MatrixXd points(m, 10);
    Eigen::VectorXd arc(m);
    for (int i = 0; i < m; ++i)
    {
      const double t = 4.0 * (i + 0.8 * uniform(random)) / m;
      arc(i) = t;
      points.row(i) = Curve(t).transpose();
    }
    Parameters parameters;
    parameters.Neighbors = 6;
    parameters.Dimensions = 1;
    const auto embedding = articulate::lle::Embed(points, parameters);
    const double rank = std::abs(RankCorrelation(embedding.Coordinates.col(0), arc));
    ARTICULATE_CHECK(failures, rank > 0.999, "the curve's embedding follows its arc length, rank correlation " << rank);
    ARTICULATE_CHECK(failures, embedding.Solver == "shift-invert", "400 points are beyond the dense limit");
    ARTICULATE_CHECK(failures, embedding.NeighborGraphComponents == 1, "one connected curve");
    ARTICULATE_CHECK(failures, std::abs(embedding.DroppedEigenvalue) < 1e-9,
      "the dropped eigenvalue is M's 0, got " << embedding.DroppedEigenvalue);
  }

  // A bent sheet (the product of two such curves, isometric to a square, in
  // 20-D): its 2-D parameters are recovered up to an affine map; the dense
  // and the shift-invert solvers give the same embedding.
  {
    const int m = 900;
    Eigen::MatrixXd parametersUV(m, 2);
    Eigen::MatrixXd points(m, 20);
    for (int i = 0; i < m; ++i)
    {
      const double u = uniform(random), v = uniform(random);
      parametersUV.row(i) << u, v;
      points.row(i) << Curve(2.0 * u).transpose(), Curve(2.0 * v).transpose();
    }

    Parameters parameters;
    parameters.Neighbors = 10;
    parameters.Dimensions = 2;
    parameters.Solver = EigenSolver::Dense;
    const auto dense = articulate::lle::Embed(points, parameters);
    parameters.Solver = EigenSolver::ShiftInvert;
    const auto sparse = articulate::lle::Embed(points, parameters);
    ARTICULATE_CHECK(failures, sparse.Solver == "shift-invert", "the solver asked for");
    const double share = ExplainedShare(dense.Coordinates, parametersUV);
    ARTICULATE_CHECK(failures, share > 0.97, "the sheet's parameters are an affine map of its embedding: " << share);
    const double agreement = ColumnAgreement(dense.Coordinates, sparse.Coordinates);
    ARTICULATE_CHECK(failures, agreement > 1.0 - 1e-8, "dense and shift-invert agree: " << agreement);
    ARTICULATE_CHECK(failures, (dense.Eigenvalues - sparse.Eigenvalues).cwiseAbs().maxCoeff() < 1e-10,
      "the same eigenvalues " << dense.Eigenvalues.transpose() << " / " << sparse.Eigenvalues.transpose());

    // The embedding's constraints: orthonormal columns, orthogonal to the
    // constant vector (centred).
    const Eigen::MatrixXd gram = dense.Coordinates.transpose() * dense.Coordinates;
    ARTICULATE_CHECK(failures, (gram - Eigen::MatrixXd::Identity(2, 2)).cwiseAbs().maxCoeff() < 1e-9,
      "unit, orthogonal eigenvectors");
    ARTICULATE_CHECK(failures, dense.Coordinates.colwise().sum().cwiseAbs().maxCoeff() < 1e-5, "centred: " << dense.Coordinates.colwise().sum() << " eigenvalues " << dense.DroppedEigenvalue << " " << dense.Eigenvalues.transpose());

    // Out of sample: a point of the sheet not embedded lands where an affine
    // map of its parameters puts it, like the embedded ones.
    Eigen::MatrixXd others(50, 20);
    Eigen::MatrixXd othersUV(50, 2);
    for (int i = 0; i < 50; ++i)
    {
      const double u = 0.1 + 0.8 * uniform(random), v = 0.1 + 0.8 * uniform(random);
      othersUV.row(i) << u, v;
      others.row(i) << Curve(2.0 * u).transpose(), Curve(2.0 * v).transpose();
    }
    const Eigen::MatrixXd placed = articulate::lle::PlaceOutOfSample(points, dense.Coordinates, others, parameters);
    Eigen::MatrixXd design(m, 3);
    design << parametersUV, Eigen::VectorXd::Ones(m);
    const Eigen::MatrixXd map = design.colPivHouseholderQr().solve(dense.Coordinates);
    Eigen::MatrixXd othersDesign(50, 3);
    othersDesign << othersUV, Eigen::VectorXd::Ones(50);
    const Eigen::MatrixXd predicted = othersDesign * map;
    const double spread = dense.Coordinates.cwiseAbs().maxCoeff();
    const double error = (placed - predicted).rowwise().norm().maxCoeff();
    ARTICULATE_CHECK(failures, error < 0.1 * spread,
      "placed points sit where the embedded ones do: " << error << " of " << spread);
  }

  // Weights: a point in the affine span of its neighbours is reconstructed
  // (Eq. 6.3) and the weights sum to one.
  {
    Eigen::MatrixXd neighbours(3, 4);
    neighbours << 1, 0, 0, 2, 0, 1, 0, -1, 0, 0, 1, 3;
    const Eigen::RowVectorXd x = 0.2 * neighbours.row(0) + 0.5 * neighbours.row(1) + 0.3 * neighbours.row(2);
    const Eigen::VectorXd w = articulate::lle::ReconstructionWeights(x, neighbours, 1e-9);
    ARTICULATE_CHECK(failures, std::abs(w.sum() - 1.0) < 1e-12, "weights sum to 1");
    ARTICULATE_CHECK(failures, (w.transpose() * neighbours - x).norm() < 1e-6, "exact reconstruction " << w.transpose());
  }

  // Duplicates: every point three times; regularization keeps the weights
  // finite and the embedding is a number.
  {
    const int m = 60;
    Eigen::MatrixXd points(3 * m, 2);
    for (int i = 0; i < m; ++i)
    {
      const double t = 3.0 * i / m;
      for (int c = 0; c < 3; ++c)
      {
        points.row(3 * i + c) << t, std::sin(t);
      }
    }
    Parameters parameters;
    parameters.Neighbors = 6;
    parameters.Dimensions = 1;
    const auto embedding = articulate::lle::Embed(points, parameters);
    ARTICULATE_CHECK(failures, embedding.Coordinates.allFinite(), "duplicates give finite coordinates");
    for (int i = 0; i < m; ++i)
    {
      ARTICULATE_CHECK(failures, embedding.Neighbors(3 * i, 0) != 3 * i, "a point is not its own neighbour");
    }
  }

  // Held poses: along a curve, 10 tight groups of 7 points (each point's 6
  // nearest are its group: 10 closed classes, so standard LLE's bottom
  // eigenvectors are 10-fold degenerate) with 3 passing points between
  // neighbouring groups. The automatic rule makes the neighbourhoods
  // symmetric, and the groups come out in their order along the curve, with
  // either solver.
  {
    std::vector<double> times;
    for (int group = 0; group < 10; ++group)
    {
      for (int j = 0; j < 7; ++j)
      {
        times.push_back(group + 0.002 * j);
      }
      for (int j = 1; group < 9 && j <= 3; ++j)
      {
        times.push_back(group + 0.25 * j);
      }
    }
    Eigen::MatrixXd points(static_cast<Eigen::Index>(times.size()), 10);
    for (std::size_t i = 0; i < times.size(); ++i)
    {
      points.row(static_cast<Eigen::Index>(i)) = Curve(0.4 * times[i]).transpose();
    }
    const Eigen::VectorXd t = Eigen::Map<const Eigen::VectorXd>(times.data(), static_cast<Eigen::Index>(times.size()));
    for (const EigenSolver solver : { EigenSolver::Dense, EigenSolver::ShiftInvert })
    {
      Parameters parameters;
      parameters.Neighbors = 6;
      parameters.Dimensions = 1;
      parameters.Solver = solver;
      const auto embedding = articulate::lle::Embed(points, parameters);
      const double rank = std::abs(RankCorrelation(embedding.Coordinates.col(0), t));
      ARTICULATE_CHECK(failures, embedding.ClosedNeighborClasses == 10 && embedding.SymmetricNeighborhoods,
        "held poses: " << embedding.ClosedNeighborClasses << " closed classes, symmetric " << embedding.SymmetricNeighborhoods);
      ARTICULATE_CHECK(failures, rank > 0.99, "held poses unroll the curve (" << embedding.Solver << "): rank correlation " << rank);
      ARTICULATE_CHECK(failures, articulate::lle::DescribeNeighborGraph(embedding).find("10 closed classes") != std::string::npos,
        "the note: " << articulate::lle::DescribeNeighborGraph(embedding));
    }
    Parameters nearest;
    nearest.Neighbors = 6;
    nearest.Dimensions = 1;
    nearest.Neighborhood = articulate::lle::NeighborhoodRule::Nearest;
    const auto standard = articulate::lle::Embed(points, nearest);
    ARTICULATE_CHECK(failures, !standard.SymmetricNeighborhoods && standard.ClosedNeighborClasses == 10,
      "the Nearest rule keeps the k nearest");
  }

  // Separate parts: two arcs of the curve far apart (each point's neighbours
  // on its own arc) are joined at their closest ends and unroll as one.
  {
    const int half = 60;
    Eigen::MatrixXd points(2 * half, 10);
    Eigen::VectorXd t(2 * half);
    for (int i = 0; i < 2 * half; ++i)
    {
      t(i) = i < half ? 1.5 * i / half : 3.0 + 1.5 * (i - half) / half;
      points.row(i) = Curve(t(i)).transpose();
    }
    Parameters parameters;
    parameters.Neighbors = 6;
    parameters.Dimensions = 1;
    const auto embedding = articulate::lle::Embed(points, parameters);
    const double rank = std::abs(RankCorrelation(embedding.Coordinates.col(0), t));
    ARTICULATE_CHECK(failures, embedding.NeighborGraphComponents == 2 && embedding.JoiningEdges == 1,
      "two arcs: " << embedding.NeighborGraphComponents << " parts joined by " << embedding.JoiningEdges << " edges");
    ARTICULATE_CHECK(failures, rank > 0.99, "the joined arcs unroll as one: rank correlation " << rank);
  }

  // Bad input: each refused with its reason.
  {
    auto refuses = [&](const Eigen::MatrixXd& points, int k, int d, const std::string& expected) {
      Parameters parameters;
      parameters.Neighbors = k;
      parameters.Dimensions = d;
      try
      {
        articulate::lle::Embed(points, parameters);
        ARTICULATE_CHECK(failures, false, "accepted: " << expected);
      }
      catch (const std::invalid_argument& e)
      {
        ARTICULATE_CHECK(failures, std::string(e.what()).find(expected) != std::string::npos,
          "reason \"" << e.what() << "\" mentions \"" << expected << "\"");
      }
    };
    const Eigen::MatrixXd few = Eigen::MatrixXd::Random(5, 3);
    refuses(few, 6, 2, "at least 7 points");
    refuses(Eigen::MatrixXd::Random(50, 3), 4, 6, "need at least as many neighbours");
    refuses(Eigen::MatrixXd::Random(50, 3), 0, 1, "at least 1 neighbour");
    Eigen::MatrixXd withNaN = Eigen::MatrixXd::Random(50, 3);
    withNaN(17, 1) = std::numeric_limits<double>::quiet_NaN();
    refuses(withNaN, 6, 2, "row 18");
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
