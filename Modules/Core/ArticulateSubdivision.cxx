#include "ArticulateSubdivision.h"

#include <opensubdiv/far/stencilTableFactory.h>
#include <opensubdiv/far/topologyDescriptor.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace articulate
{
Subdivision SubdivideUniformly(long long vertices, const std::vector<std::vector<long long>>& polygons, int levels)
{
  using namespace OpenSubdiv;
  Subdivision result;
  if (levels <= 0 || polygons.empty())
  {
    result.Weights.resize(vertices, vertices);
    result.Weights.setIdentity();
    result.Polygons = polygons;
    return result;
  }
  bool triangles = true;
  std::vector<int> counts, indices;
  for (const auto& p : polygons)
  {
    triangles = triangles && p.size() == 3;
    counts.push_back(static_cast<int>(p.size()));
    for (long long i : p)
    {
      if (i < 0 || i >= vertices)
      {
        throw std::runtime_error("a polygon names vertex " + std::to_string(i) + " of " + std::to_string(vertices));
      }
      indices.push_back(static_cast<int>(i));
    }
  }
  Far::TopologyDescriptor descriptor;
  descriptor.numVertices = static_cast<int>(vertices);
  descriptor.numFaces = static_cast<int>(polygons.size());
  descriptor.numVertsPerFace = counts.data();
  descriptor.vertIndicesPerFace = indices.data();
  Sdc::Options options;
  // The face's outline, the mouth and the eyes are boundaries: keep them smooth curves.
  options.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
  using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  std::unique_ptr<Far::TopologyRefiner> refiner(
    Factory::Create(descriptor, Factory::Options(triangles ? Sdc::SCHEME_LOOP : Sdc::SCHEME_CATMARK, options)));
  if (!refiner)
  {
    throw std::runtime_error("OpenSubdiv refused the mesh's topology");
  }
  refiner->RefineUniform(Far::TopologyRefiner::UniformOptions(levels));
  // The last level's vertices straight from the original ones.
  Far::StencilTableFactoryReal<double>::Options stencilOptions;
  stencilOptions.generateIntermediateLevels = false;
  stencilOptions.factorizeIntermediateLevels = true;
  stencilOptions.generateOffsets = true;
  std::unique_ptr<const Far::StencilTableReal<double>> stencils(
    Far::StencilTableFactoryReal<double>::Create(*refiner, stencilOptions));
  const int refined = stencils->GetNumStencils();
  std::vector<Eigen::Triplet<double>> entries;
  const auto& sizes = stencils->GetSizes();
  const auto& offsets = stencils->GetOffsets();
  const auto& controls = stencils->GetControlIndices();
  const auto& weights = stencils->GetWeights();
  for (int s = 0; s < refined; ++s)
  {
    for (int k = 0; k < sizes[s]; ++k)
    {
      entries.emplace_back(s, controls[offsets[s] + k], weights[offsets[s] + k]);
    }
  }
  result.Weights.resize(refined, vertices);
  result.Weights.setFromTriplets(entries.begin(), entries.end());
  const Far::TopologyLevel& last = refiner->GetLevel(levels);
  for (int f = 0; f < last.GetNumFaces(); ++f)
  {
    const Far::ConstIndexArray v = last.GetFaceVertices(f);
    result.Polygons.emplace_back(v.begin(), v.end());
  }
  return result;
}

std::vector<std::array<double, 3>> Refine(const Subdivision& subdivision, const std::vector<std::array<double, 3>>& points)
{
  const Eigen::Index n = subdivision.Weights.cols();
  Eigen::MatrixXd coarse(n, 3);
  for (Eigen::Index v = 0; v < n; ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      coarse(v, c) = points[static_cast<std::size_t>(v)][c];
    }
  }
  const Eigen::MatrixXd fine = subdivision.Weights * coarse;
  std::vector<std::array<double, 3>> refined(static_cast<std::size_t>(fine.rows()));
  for (Eigen::Index v = 0; v < fine.rows(); ++v)
  {
    refined[static_cast<std::size_t>(v)] = { fine(v, 0), fine(v, 1), fine(v, 2) };
  }
  return refined;
}
} // namespace articulate
