/**
 * @file ArticulateRegistrationCommands.h
 * @brief `articulate flow` and `articulate register` (module Registration).
 */
#ifndef ArticulateRegistrationCommands_h
#define ArticulateRegistrationCommands_h

#include "ArticulateCommandLine.h"

#include <string>
#include <vector>

namespace articulate
{
namespace cli
{
void AddRegistrationCommands(CLI::App& app, std::vector<Command>& commands);

/// `articulate register CORPUS --map MAP_SIZE` with the other defaults.
void RunRegisterCorpus(const std::string& corpus, const std::string& mapSize);
/// The demo's registration, then its meshes against the simulator's truth over the face.
void RunRegisterDemo(const std::string& corpus, const std::string& mapSize);
/// After the model stage: the registered meshes against the truth over the model's region.
void ReportRegistrationOverRegion(const std::string& corpus);
} // namespace cli
} // namespace articulate

#endif
