/**
 * @file RegisteredVertexTruth.h
 * @brief Where the simulator's truth puts each registered vertex in any frame of a simulated corpus.
 *
 * Each vertex of the reference frame's registered mesh gets the true surface
 * point under it (the `TrueCorrespondence` of the nearest decoded reference
 * pixel); in frame f of a sequence, the truth's pixel showing that surface
 * point (nearest correspondence, within a tolerance) gives the point's true
 * camera position, moved into the reference frame's head pose
 * (`truth/<id>/pose.tsv`; the truth is `truth/<id>/scans.pvd` for a corpus
 * simulated as camera images, the scans themselves for one simulated as
 * scans): where the registered vertex, and anything made from it (a model's
 * reconstruction, a synthesis), should be. vtkRegistrationAccuracy measures
 * the registration with it; the Synthesis benchmark the syntheses. Not
 * wrapped: a plain C++ helper of Simulation.
 */
#ifndef RegisteredVertexTruth_h
#define RegisteredVertexTruth_h

#include "ArticulateSimulationModule.h" // For export macro

#include <Eigen/Core>

#include <memory> // For std::unique_ptr
#include <string> // For std::string
#include <vector> // For std::vector

class vtkPolyData;
template <class T>
class vtkSmartPointer;

namespace articulate
{
/// A registered frame's mesh (a `.vtp` of registered/<id>/frames/); std::runtime_error when the file holds none.
ARTICULATESIMULATION_EXPORT vtkSmartPointer<vtkPolyData> ReadRegisteredMesh(const std::string& file);

class ARTICULATESIMULATION_EXPORT RegisteredVertexTruth
{
public:
  /// Reads the corpus's registration summary and reference frame; std::runtime_error "FILE: reason" when it cannot.
  explicit RegisteredVertexTruth(const std::string& corpus);
  ~RegisteredVertexTruth();
  RegisteredVertexTruth(const RegisteredVertexTruth&) = delete;
  RegisteredVertexTruth& operator=(const RegisteredVertexTruth&) = delete;

  /// The registered meshes' number of vertices.
  long long GetNumberOfVertices() const;
  /// The frames of a sequence the truth has (scans and poses).
  int GetNumberOfFrames(const std::string& sequence);

  /**
   * The true positions of `vertices` in frame `frame` of `sequence`, in the
   * reference frame's head pose: one row a vertex, NaN where no pixel of
   * the truth shows its surface point within `tolerance` (a difference of
   * true correspondences). Frames of one sequence are fastest in order.
   */
  Eigen::MatrixXd TruePositions(
    const std::string& sequence, int frame, const std::vector<long long>& vertices, double tolerance = 1.5);

private:
  struct Internals;
  std::unique_ptr<Internals> Data;
};
} // namespace articulate

#endif
