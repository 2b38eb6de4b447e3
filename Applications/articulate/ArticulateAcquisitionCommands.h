/**
 * @file ArticulateAcquisitionCommands.h
 * @brief `articulate decode` (module Acquisition).
 */
#ifndef ArticulateAcquisitionCommands_h
#define ArticulateAcquisitionCommands_h

#include "ArticulateCommandLine.h"

namespace articulate
{
namespace cli
{
void AddAcquisitionCommands(CLI::App& app, std::vector<Command>& commands);
} // namespace cli
} // namespace articulate

#endif
