/**
 * @file ArticulateAcquisitionCommands.h
 * @brief `articulate decode`, `import-raw` and `pcd` (module Acquisition).
 */
#ifndef ArticulateAcquisitionCommands_h
#define ArticulateAcquisitionCommands_h

#include "ArticulateCommandLine.h"

namespace articulate
{
namespace cli
{
void AddAcquisitionCommands(CLI::App& app, std::vector<Command>& commands);
/// `decode` alone (ArticulateDecodeCommand.cxx); AddAcquisitionCommands adds it.
void AddDecodeCommand(CLI::App& app, std::vector<Command>& commands);
/// `articulate calibrate`: calibration.json from chessboard captures.
void AddCalibrateCommand(CLI::App& app, std::vector<Command>& commands);

/// The demo's decode: the corpus, then its scans against the simulator's truth.
void RunDecodeDemo(const std::string& corpus);
} // namespace cli
} // namespace articulate

#endif
