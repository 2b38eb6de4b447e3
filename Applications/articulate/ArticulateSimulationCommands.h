/**
 * @file ArticulateSimulationCommands.h
 * @brief `articulate simulate` (module Simulation).
 */
#ifndef ArticulateSimulationCommands_h
#define ArticulateSimulationCommands_h

#include "ArticulateCommandLine.h"

#include <string>

namespace articulate
{
namespace cli
{
struct SimulateOptions
{
  std::string Out;
  std::string Sentences = "short";
  int Count = 0; ///< the first Count sentences of the set (0: all)
  std::string Size = "640x480";
  std::string Level = "scans";
  unsigned Seed = 1;
  bool Expressions = false;
  std::string Face;
  std::string Landmarks;
  std::string Identity;
};

void AddSimulationCommands(CLI::App& app, std::vector<Command>& commands);

/// Runs `simulate` (also the demo's first stage).
void RunSimulate(const SimulateOptions& options);
} // namespace cli
} // namespace articulate

#endif
