/**
 * @file ModelFolder.h
 * @brief A model given as its folder or its mesh, and what travels with a model derived from it.
 *
 * A model folder (`model.vtp` + `model.json`, vtkMorphableModelWriter) holds
 * the coefficient table of its corpus beside it (`coefficients.tsv`). A model
 * derived from it by identity transfer or head completion (thesis 9.1-9.2)
 * keeps the same parameterization, so the table goes with it and every
 * animation of the original plays on the new one; the original's silent
 * frames give the neutral face the transfer starts from.
 */
#ifndef ModelFolder_h
#define ModelFolder_h

#include "ArticulateModelModule.h" // For export macro

#include <string> // For std::string
#include <vector> // For std::vector

namespace articulate
{
/// The mesh of a model given as its folder (model.vtp inside) or as its .vtp.
ARTICULATEMODEL_EXPORT std::string ModelMeshOf(const std::string& model);

/**
 * The neutral face of a model folder as coefficients: the mean of the first
 * `components` coefficients over the silent frames of its coefficients.tsv
 * (SilentMeanCoefficients). Empty, with `note` saying so, where the model has
 * no table beside it (its mean is then the neutral face). Throws
 * std::runtime_error "FILE: reason" for a table that cannot be read.
 */
ARTICULATEMODEL_EXPORT std::vector<double> NeutralCoefficientsOf(
  const std::string& model, int components, std::string& note);

/// Copies the model folder's coefficients.tsv into `folder` where there is one;
/// returns whether it did.
ARTICULATEMODEL_EXPORT bool CopyModelCoefficients(const std::string& model, const std::string& folder);
}

#endif
