/**
 * @file ArticulatePreprocessingCommands.h
 * @brief `articulate preprocess` (module Preprocessing).
 */
#ifndef ArticulatePreprocessingCommands_h
#define ArticulatePreprocessingCommands_h

#include "ArticulateCommandLine.h"

#include <string>
#include <vector>

namespace articulate
{
namespace cli
{
void AddPreprocessingCommands(CLI::App& app, std::vector<Command>& commands);

/// `articulate preprocess CORPUS` with the defaults.
void RunPreprocessCorpus(const std::string& corpus);
} // namespace cli
} // namespace articulate

#endif
