/**
 * @file ArticulateExportCommands.h
 * @brief `articulate export`: an animation or a registered sequence as .glb, video, mouth cues and meshes.
 */
#ifndef ArticulateExportCommands_h
#define ArticulateExportCommands_h

#include "ArticulateCommandLine.h"

#include <string>
#include <vector>

namespace articulate
{
namespace cli
{
void AddExportCommands(CLI::App& app, std::vector<Command>& commands);
/// The demo's export of its synthesis into OUT: .glb, cues, and the video where it can render.
void RunExportDemo(const std::string& animation, const std::string& out);
} // namespace cli
} // namespace articulate

#endif
