/**
 * @file ArticulateAnalysisCommands.h
 * @brief `articulate analyze` (the viseme analysis of a corpus) and `articulate lle` (LLE of any point set).
 */
#ifndef ArticulateAnalysisCommands_h
#define ArticulateAnalysisCommands_h

#include "ArticulateCommandLine.h"

#include <string>
#include <vector>

namespace articulate
{
namespace cli
{
void AddAnalysisCommands(CLI::App& app, std::vector<Command>& commands);
/// The demo's analysis of a corpus (defaults), printing the viseme table.
void RunAnalyzeCorpus(const std::string& corpus);
} // namespace cli
} // namespace articulate

#endif
