/**
 * @file TruthLipReference.h
 * @brief The simulator's truth as the reference of the synthesis evaluation (SynthesisEvaluation.h).
 *
 * A held-out frame's lip vertices where the truth puts them
 * (RegisteredVertexTruth.h): what a synthesis from a simulated corpus should
 * give, registration and model errors included. Not wrapped: a plain C++
 * helper of Simulation, for the demo and the Synthesis benchmark.
 */
#ifndef TruthLipReference_h
#define TruthLipReference_h

#include "ArticulateSimulationModule.h" // For export macro
#include "SynthesisEvaluation.h"        // For articulate::synthesis::LipReference

#include <string> // For std::string

namespace articulate
{
/// The truth of a simulated, registered corpus; RegisteredVertexTruth's errors when it has none.
ARTICULATESIMULATION_EXPORT synthesis::LipReference TruthLipReference(const std::string& corpus);
} // namespace articulate

#endif
