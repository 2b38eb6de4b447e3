/**
 * @file ArticulateCameraCommands.h
 * @brief `articulate capture` (module Camera, where Aravis is found).
 */
#ifndef ArticulateCameraCommands_h
#define ArticulateCameraCommands_h

#include "ArticulateCommandLine.h"

#include <vector>

namespace articulate
{
namespace cli
{
void AddCameraCommands(CLI::App& app, std::vector<Command>& commands);
} // namespace cli
} // namespace articulate

#endif
