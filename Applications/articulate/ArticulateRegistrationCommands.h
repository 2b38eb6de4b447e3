/**
 * @file ArticulateRegistrationCommands.h
 * @brief `articulate flow` (module Registration).
 */
#ifndef ArticulateRegistrationCommands_h
#define ArticulateRegistrationCommands_h

#include "ArticulateCommandLine.h"

#include <vector>

namespace articulate
{
namespace cli
{
void AddRegistrationCommands(CLI::App& app, std::vector<Command>& commands);
} // namespace cli
} // namespace articulate

#endif
