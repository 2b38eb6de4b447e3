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
} // namespace cli
} // namespace articulate

#endif
