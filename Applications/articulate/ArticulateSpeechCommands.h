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

/**
 * The Speech stage of `articulate demo`: a small session of sequences, each
 * as the scanner records it (an unknown audio lead, the start beep, a still
 * second, a sentence spoken by espeak-ng, the end beep after a whole number of
 * 40 Hz frames), with espeak-ng's timing and the beep times as truth in
 * truth/; then `label` on it, and the error against the truth printed.
 */
void RunSpeechDemo(const std::string& corpus);
} // namespace cli
} // namespace articulate

#endif
