/**
 * @file ArticulateIdentityCommands.h
 * @brief `articulate heads`, `identity-model`, `identity`, `complete`: other people (thesis chapter 9).
 */
#ifndef ArticulateIdentityCommands_h
#define ArticulateIdentityCommands_h

#include "ArticulateCommandLine.h"

#include <vector>

namespace articulate
{
namespace cli
{
void AddIdentityCommands(CLI::App& app, std::vector<Command>& commands);
} // namespace cli
} // namespace articulate

#endif
