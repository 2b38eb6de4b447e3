/**
 * @file ArticulateViewCommands.h
 * @brief `articulate view`: the inspection window that fits a corpus, a model, an animation or an analysis.
 */
#ifndef ArticulateViewCommands_h
#define ArticulateViewCommands_h

#include "ArticulateCommandLine.h"

#include <vector>

namespace articulate
{
namespace cli
{
void AddViewCommands(CLI::App& app, std::vector<Command>& commands);
} // namespace cli
} // namespace articulate

#endif
