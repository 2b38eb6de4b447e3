/**
 * @file ArticulateCoreCommands.h
 * @brief `articulate segments`, `phonemes` and `info` (module Core).
 */
#ifndef ArticulateCoreCommands_h
#define ArticulateCoreCommands_h

#include "ArticulateCommandLine.h"

namespace articulate
{
namespace cli
{
void AddCoreCommands(CLI::App& app, std::vector<Command>& commands);
} // namespace cli
} // namespace articulate

#endif
