/**
 * @file ArticulateSpeechCommands.h
 * @brief `articulate speak`, `align` and `label` (module Speech).
 */
#ifndef ArticulateSpeechCommands_h
#define ArticulateSpeechCommands_h

#include "ArticulateCommandLine.h"

namespace CLI
{
class App;
}

namespace articulate
{
namespace cli
{
/// Adds the Speech module's commands to the application.
void AddSpeechCommands(CLI::App& app, std::vector<Command>& commands);
/// `label` alone (ArticulateLabelCommand.cxx); AddSpeechCommands adds it.
void AddLabelCommand(CLI::App& app, std::vector<Command>& commands);

/**
 * The Speech stage of `articulate demo`: `label` on a simulated corpus, and
 * its errors against the simulator's truth (beep times, phoneme timing).
 */
void RunSpeechDemo(const std::string& corpus);
} // namespace cli
} // namespace articulate

#endif
