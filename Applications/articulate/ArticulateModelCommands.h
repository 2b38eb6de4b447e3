/**
 * @file ArticulateModelCommands.h
 * @brief `articulate model`: the morphable model of a registered corpus.
 */
#ifndef ArticulateModelCommands_h
#define ArticulateModelCommands_h

#include "ArticulateCommandLine.h"

#include <string>
#include <vector>

namespace articulate
{
namespace cli
{
void AddModelCommands(CLI::App& app, std::vector<Command>& commands);
/// The demo's model of a corpus (defaults); returns the reconstruction RMS (mm).
double RunModelCorpus(const std::string& corpus, int components);
} // namespace cli
} // namespace articulate

#endif
