/**
 * @file ArticulateSynthesisCommands.h
 * @brief `articulate synthesize`: a new utterance's face from the corpus's triphones.
 */
#ifndef ArticulateSynthesisCommands_h
#define ArticulateSynthesisCommands_h

#include "ArticulateCommandLine.h"

#include <string>
#include <vector>

namespace articulate
{
namespace cli
{
void AddSynthesisCommands(CLI::App& app, std::vector<Command>& commands);
/// The demo's synthesis of a text not in its corpus, into OUT.
void RunSynthesizeText(const std::string& corpus, const std::string& text, const std::string& out);
/// `articulate speak TEXT --model MODEL -o OUT`: the text spoken by espeak-ng and
/// synthesized by the triphone method from the model's corpus (MODEL/.., its analysis).
void RunSpeakWithModel(const std::string& text, const std::string& model, const std::string& out,
  const std::string& voice, int wordsPerMinute);
/// `articulate triphones CORPUS`: the triphone database to MODEL/triphone-database.tsv (or OUT).
void RunTriphoneDatabase(const std::string& corpus, const std::string& model, const std::string& analysis, const std::string& out);
/// The demo's evaluation: each recorded sentence synthesized from the others, LVE of the three methods.
void RunSynthesisEvaluation(const std::string& corpus);
} // namespace cli
} // namespace articulate

#endif
