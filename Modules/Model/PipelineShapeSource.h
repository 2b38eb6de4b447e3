/**
 * @file PipelineShapeSource.h
 * @brief Training vectors pulled from pipeline connections, one time step at a time.
 *
 * Each connection is a sequence of registered meshes (vtkRegisteredMeshReader
 * or any filter giving such time steps). Read(j) asks the connection's
 * producer for the time step of vector j and copies its points: one mesh in
 * memory at a time, however long the corpus. The first read of each vector
 * also adds its `Texture` to the mean texture. Not wrapped: a plain C++
 * helper of Model.
 */
#ifndef PipelineShapeSource_h
#define PipelineShapeSource_h

#include "ArticulateModelModule.h" // For export macro
#include "MorphableModel.h"
#include "WeightedPCA.h"

#include <string> // For std::string
#include <vector> // For std::vector

class vtkAlgorithmOutput;
class vtkPolyData;

namespace articulate
{
class ARTICULATEMODEL_EXPORT PipelineShapeSource : public ShapeVectorSource
{
public:
  /**
   * Adds every `every`-th time step of the connection (all when it has no
   * time steps). The connection's first frame fixes, for the first
   * connection, the vertex count every other frame must have.
   */
  void AddConnection(vtkAlgorithmOutput* connection, int every);

  Eigen::Index GetNumberOfVectors() override { return static_cast<Eigen::Index>(this->Steps.size()); }
  Eigen::Index GetDimension() override { return 3 * this->Vertices; }
  void Read(Eigen::Index j, Eigen::Ref<Eigen::VectorXd> shape) override;

  /// The mesh of vector j (pulled again): its topology and texture.
  vtkPolyData* Update(Eigen::Index j);
  /// The mean of the textures of the vectors read so far.
  std::vector<double> GetMeanTexture() const;
  /// Sequence and frame of every vector (from the meshes' field data, after a read).
  const std::vector<TrainingFrame>& GetFrames() const { return this->Frames; }
  /// The time step of vector j.
  double GetTime(Eigen::Index j) const { return this->Steps[static_cast<std::size_t>(j)].Time; }
  /// Which connection (0, 1, ... in the order added) vector j comes from.
  int GetConnection(Eigen::Index j) const { return this->Steps[static_cast<std::size_t>(j)].Input; }

private:
  struct Step
  {
    vtkAlgorithmOutput* Connection;
    double Time;
    bool Timed;
    int Input;
  };
  int Connections = 0;
  std::vector<Step> Steps;
  std::vector<bool> Seen;
  std::vector<TrainingFrame> Frames;
  std::vector<double> TextureSum;
  long TextureCount = 0;
  Eigen::Index Vertices = 0;
};
} // namespace articulate

#endif
