#include "MouthRegion.h"

#include "vtkCellArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace articulate
{
namespace
{
vtkIdType Root(std::vector<vtkIdType>& parent, vtkIdType v)
{
  while (parent[static_cast<std::size_t>(v)] != v)
  {
    parent[static_cast<std::size_t>(v)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(v)])];
    v = parent[static_cast<std::size_t>(v)];
  }
  return v;
}

double Quantile(std::vector<double>& values, double q)
{
  const std::size_t k = std::min(values.size() - 1, static_cast<std::size_t>(q * (values.size() - 1) + 0.5));
  std::nth_element(values.begin(), values.begin() + static_cast<long>(k), values.end());
  return values[k];
}
} // namespace

Eigen::VectorXd FindMouthRegion(ShapeVectorSource& source,
  const std::function<int(Eigen::Index)>& speaking, vtkPolyData* reference, const MouthRegionOptions& options)
{
  RankCommunicator alone;
  RankCommunicator& ranks = options.Communicator ? *options.Communicator : alone;
  const Eigen::Index local = source.GetNumberOfVectors();
  const Eigen::Index d = source.GetDimension();
  const Eigen::Index n = d / 3;
  const RankShare share = ShareOf(ranks, local);
  const Eigen::Index m = share.Total, offset = share.Offset;
  // Frames evenly spread over the corpus, sorted into speaking and silent:
  // about SampleFrames of each kind are read, however long the corpus.
  Eigen::VectorXd shape(d);
  const Eigen::Index stride = std::max<Eigen::Index>(1, m / (2 * std::max(3, options.SampleFrames)));
  std::vector<double> kept[2];
  for (Eigen::Index j = (offset + stride - 1) / stride * stride; j < offset + local; j += stride)
  {
    source.Read(j - offset, shape);
    const int kind = speaking(j - offset);
    if (kind == 0 || kind == 1)
    {
      kept[kind].insert(kept[kind].end(), shape.data(), shape.data() + d);
    }
  }
  Eigen::MatrixXd samples[2];
  for (int kind = 0; kind < 2; ++kind)
  {
    const std::vector<double> all = ranks.GatherAll(kept[kind]);
    samples[kind] = Eigen::Map<const Eigen::MatrixXd>(all.data(), d, static_cast<Eigen::Index>(all.size()) / d);
  }
  if (samples[0].cols() < 3 || samples[1].cols() < 3)
  {
    throw std::runtime_error("the mouth region needs at least 3 silent and 3 speaking frames (there are " +
      std::to_string(samples[0].cols()) + " and " + std::to_string(samples[1].cols()) +
      " among those looked at): label the corpus (articulate label), or give --region face or a region file");
  }
  // Each vertex's rest (median over the silent frames), and its speech
  // activity: the median distance from rest while speaking, less while silent.
  Eigen::VectorXd activity(n);
  std::vector<Eigen::Vector3d> rest(static_cast<std::size_t>(n));
  vtkSMPTools::For(0, n, [&](Eigen::Index begin, Eigen::Index end) {
    std::vector<double> values;
    for (Eigen::Index v = begin; v < end; ++v)
    {
      Eigen::Vector3d median;
      values.resize(static_cast<std::size_t>(samples[0].cols()));
      for (int c = 0; c < 3; ++c)
      {
        for (Eigen::Index i = 0; i < samples[0].cols(); ++i)
        {
          values[static_cast<std::size_t>(i)] = samples[0](3 * v + c, i);
        }
        median(c) = Quantile(values, 0.5);
      }
      rest[static_cast<std::size_t>(v)] = median;
      double spread[2];
      for (int kind = 0; kind < 2; ++kind)
      {
        values.resize(static_cast<std::size_t>(samples[kind].cols()));
        for (Eigen::Index i = 0; i < samples[kind].cols(); ++i)
        {
          values[static_cast<std::size_t>(i)] = (samples[kind].block(3 * v, i, 3, 1) - median).norm();
        }
        spread[kind] = Quantile(values, 0.5);
      }
      activity(v) = spread[1] - spread[0];
    }
  });
  std::vector<double> all(activity.data(), activity.data() + n);
  const double top = Quantile(all, 0.99);
  if (!(top > 0))
  {
    throw std::runtime_error("the face does not move more while speaking than while silent: no mouth region to find (give --region face or a region file)");
  }
  const double threshold = options.ActivityFraction * top;
  auto active = [&](vtkIdType v) { return activity(v) > threshold; };
  // Active vertices joined along the polygons' edges; the largest patch.
  std::vector<vtkIdType> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  if (vtkCellArray* polys = reference ? reference->GetPolys() : nullptr)
  {
    vtkNew<vtkIdList> cell;
    for (polys->InitTraversal(); polys->GetNextCell(cell);)
    {
      for (vtkIdType i = 0; i < cell->GetNumberOfIds(); ++i)
      {
        const vtkIdType a = cell->GetId(i), b = cell->GetId((i + 1) % cell->GetNumberOfIds());
        if (active(a) && active(b))
        {
          parent[static_cast<std::size_t>(Root(parent, a))] = Root(parent, b);
        }
      }
    }
  }
  std::vector<vtkIdType> size(static_cast<std::size_t>(n), 0);
  for (vtkIdType v = 0; v < n; ++v)
  {
    if (active(v))
    {
      ++size[static_cast<std::size_t>(Root(parent, v))];
    }
  }
  const vtkIdType largest = static_cast<vtkIdType>(std::max_element(size.begin(), size.end()) - size.begin());
  // Every vertex within Margin of the patch, measured on the face at rest.
  std::vector<Eigen::Vector3d> patch;
  const std::vector<Eigen::Vector3d>& median = rest;
  for (vtkIdType v = 0; v < n; ++v)
  {
    if (active(v) && Root(parent, v) == largest)
    {
      patch.push_back(median[static_cast<std::size_t>(v)]);
    }
  }
  const double margin2 = options.Margin * options.Margin;
  Eigen::VectorXd weights = Eigen::VectorXd::Zero(n);
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType v = begin; v < end; ++v)
    {
      for (const auto& p : patch)
      {
        if ((p - median[static_cast<std::size_t>(v)]).squaredNorm() <= margin2)
        {
          weights(v) = 1.0;
          break;
        }
      }
    }
  });
  return weights;
}
} // namespace articulate
