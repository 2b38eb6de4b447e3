/**
 * @file IdentityFit.h
 * @brief Fitting an identity model to a face, and where each vertex of the face lies on it (thesis 9.1-9.2).
 *
 * Plain C++ kernel of the Model module. The identity model is a PCA of many
 * people's neutral heads in correspondence (vtkIdentityModel); a face - the
 * viseme model's neutral face, or a novel person's mesh - is brought into it
 * as the thesis does after Blanz & Vetter: a similarity transform from
 * corresponding feature points (the landmark maps of both), then alternately
 * the closest points of the face on the model's surface, the coefficients
 * that bring the model's surface to them (least squares with the model's
 * prior: a Gaussian of the components' standard deviations against a noise
 * of NoiseDeviation mm), and the similarity transform again. The result is
 * the head of the identity model nearest the face (S_viseme of Eq. 9.2) and,
 * for every vertex of the face, the point of the model's surface it maps to
 * (a triangle and barycentric weights): the mapping by which Eq. 9.6 carries
 * morphs of the identity model back onto the face's own vertices.
 */
#ifndef IdentityFit_h
#define IdentityFit_h

#include "ArticulateModelModule.h" // For export macro
#include "WeightedPCA.h"              // For WeightedPCABasis

#include <Eigen/Dense> // For the vectors and matrices

#include <array>  // For std::array
#include <string> // For std::string
#include <vector> // For std::vector

class vtkPolyData;
class vtkTable;

namespace articulate
{
/**
 * The seven features of a landmark map (the format of
 * Data/landmarks/mediapipe-canonical.json) in a mesh's vertex ids: left and
 * right mouth corner, the mouth's centre (between the lip centres), left and
 * right eye (the mean of their points), nose tip and chin. Each is the mean of
 * its vertices, so it moves with the shape.
 */
struct ARTICULATEMODEL_EXPORT FaceFeatures
{
  std::array<std::vector<Eigen::Index>, 7> Vertices;
  double ToMillimetres = 1.0;

  /// The features' points (3 x 7, mm) of a shape vector (x, y, z per vertex).
  Eigen::Matrix3Xd PointsOf(const Eigen::Ref<const Eigen::VectorXd>& shape) const;
};

/// The features of a landmark map's JSON text for a mesh of `numberOfPoints`
/// vertices; std::runtime_error "WHERE: reason" naming a missing key or an
/// id out of range.
ARTICULATEMODEL_EXPORT FaceFeatures ReadFaceFeatures(
  const std::string& json, const std::string& where, Eigen::Index numberOfPoints);

/// A point of a triangle mesh: its triangle's vertices and their weights.
struct ARTICULATEMODEL_EXPORT SurfacePoint
{
  std::array<Eigen::Index, 3> Vertices{ { -1, -1, -1 } };
  std::array<double, 3> Weights{ { 0.0, 0.0, 0.0 } };
  bool IsValid() const { return this->Vertices[0] >= 0; }
  /// The point on a shape vector (x, y, z per vertex).
  Eigen::Vector3d On(const Eigen::Ref<const Eigen::VectorXd>& shape) const;
};

/// The identity model as the fit needs it.
struct ARTICULATEMODEL_EXPORT IdentityBasis
{
  Eigen::VectorXd Mean;                 ///< 3n
  Eigen::MatrixXd Components;           ///< 3n x l, orthonormal directions
  Eigen::VectorXd StandardDeviations;   ///< l: sqrt of the variances
  std::vector<std::array<Eigen::Index, 3>> Surface; ///< its triangles
  FaceFeatures Features;

  Eigen::VectorXd Shape(const Eigen::Ref<const Eigen::VectorXd>& coefficients) const
  {
    return this->Mean + this->Components.leftCols(coefficients.size()) * coefficients;
  }
};

/// The basis of an identity model polydata (the morphable model format with
/// field data `LandmarkMap`); std::runtime_error naming what is missing.
ARTICULATEMODEL_EXPORT IdentityBasis IdentityBasisOf(vtkPolyData* identityModel);

struct ARTICULATEMODEL_EXPORT IdentityFitOptions
{
  /// Rounds of closest points, coefficients and similarity transform.
  int Iterations = 12;
  /// The face's noise against the model (mm): the weight of the prior.
  double NoiseDeviation = 0.5;
  /// Closest points farther than this (mm) are not the same surface (a
  /// scan's edge, the inside of the mouth) and do not pull the fit.
  double OutlierDistance = 8.0;
  /// Components used (0: all).
  int Components = 0;
  /// Whether the face may be scaled into the model (a face in other units);
  /// off, its size is the person's and the components must match it.
  bool FitScale = false;
};

struct ARTICULATEMODEL_EXPORT IdentityFitResult
{
  Eigen::VectorXd Coefficients;  ///< alpha of the fitted head
  /// The similarity transform from the face's frame into the model's.
  Eigen::Matrix4d FaceToModel = Eigen::Matrix4d::Identity();
  /// Per vertex of the face: where it lies on the fitted head (invalid for
  /// vertices farther than OutlierDistance from it).
  std::vector<SurfacePoint> Mapping;
  double RMS = 0.0;              ///< mm, over the mapped vertices
  Eigen::Index MappedVertices = 0;
  /// sqrt(sum (alpha_k / sigma_k)^2): how far the face is from the model's people.
  double Mahalanobis = 0.0;
};

/**
 * Fits the identity model to a face (3 x m points, mm) whose features are
 * `faceFeatures` (3 x 7, the same order as FaceFeatures). Only the vertices
 * `surface` marks (all when it is empty) are the face: a mesh's points that
 * no polygon uses (the inside of a mouth, say) are left unmapped. Throws
 * std::runtime_error when the features are degenerate (fewer than three
 * apart) or the face lies nowhere near the model.
 */
ARTICULATEMODEL_EXPORT IdentityFitResult FitIdentity(const IdentityBasis& model, const Eigen::Matrix3Xd& face,
  const Eigen::Matrix3Xd& faceFeatures, const IdentityFitOptions& options = {},
  const std::vector<bool>& surface = {});

/// The viseme model's neutral face fitted into an identity model.
struct ARTICULATEMODEL_EXPORT NeutralFaceFit
{
  Eigen::VectorXd Neutral;  ///< V_viseme: the model's shape at the neutral coefficients (3n)
  IdentityFitResult Fit;    ///< its fit; Fit.Coefficients give S_viseme
};

/**
 * The neutral face of a viseme model (the model polydata of
 * MorphableModel.h, and its `basis`, PolyDataToBasis) at
 * `neutralCoefficients` (none: its mean), fitted into
 * the identity model by the model's landmarks (`landmarkFile`, or its
 * `LandmarkMap` field data) over its surface's vertices. Throws
 * std::runtime_error naming what is wrong.
 */
ARTICULATEMODEL_EXPORT NeutralFaceFit FitNeutralFace(vtkPolyData* visemeModel, const WeightedPCABasis& basis,
  const IdentityBasis& identity, const std::vector<double>& neutralCoefficients, const std::string& landmarkFile,
  const IdentityFitOptions& options = {});

/// Which points of a mesh its polygons use.
ARTICULATEMODEL_EXPORT std::vector<bool> SurfaceVertices(vtkPolyData* mesh);

using Triangles = std::vector<std::array<Eigen::Index, 3>>;

/// The triangles of a polydata's polygons (fans).
ARTICULATEMODEL_EXPORT Triangles TrianglesOf(vtkPolyData* mesh);

/// sqrt(sum_k (alpha_k / sigma_k)^2): how far an identity is from the model's people.
ARTICULATEMODEL_EXPORT double MahalanobisDistance(const IdentityBasis& model, const Eigen::VectorXd& coefficients);

/// The closest points of `points` (3 x m) on the surface of `triangles` over
/// the vertices of `shape`, invalid beyond `maximumDistance`; `distances`
/// gets each one's.
ARTICULATEMODEL_EXPORT std::vector<SurfacePoint> ClosestSurfacePoints(const Triangles& triangles,
  const Eigen::Ref<const Eigen::VectorXd>& shape, const Eigen::Matrix3Xd& points, double maximumDistance,
  std::vector<double>* distances = nullptr);

/**
 * An identity's coefficients as a text file: one number a line (alpha_1
 * first), `#` comments. Write is atomic; Read throws std::runtime_error
 * "FILE: reason" for a missing file, a word that is not a number, or none.
 */
ARTICULATEMODEL_EXPORT void WriteIdentityCoefficients(const std::string& file, const Eigen::VectorXd& coefficients);
ARTICULATEMODEL_EXPORT Eigen::VectorXd ReadIdentityCoefficients(const std::string& file);

/**
 * The landmark map's JSON text of `mesh`: the file when one is named, else
 * the mesh's `LandmarkMap` field data; std::runtime_error "WHAT has no
 * landmark map ..." when there is neither.
 */
ARTICULATEMODEL_EXPORT std::string LandmarkMapText(vtkPolyData* mesh, const std::string& file, const std::string& what);

/**
 * The viseme model's neutral face in its coefficients: the mean of the
 * frames of a coefficient table (vtkCoefficientTableReader) labelled silence
 * (SIL), the first `count` coefficients; std::runtime_error when no frame is.
 */
ARTICULATEMODEL_EXPORT std::vector<double> SilentMeanCoefficients(vtkTable* coefficients, int count);

/// The points of a mesh as a 3 x n matrix.
ARTICULATEMODEL_EXPORT Eigen::Matrix3Xd PointsOf(const Eigen::Ref<const Eigen::VectorXd>& shape);
} // namespace articulate

#endif
