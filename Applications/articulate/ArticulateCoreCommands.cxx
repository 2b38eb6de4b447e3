#include "ArticulateCoreCommands.h"

#include "ArticulateProgress.h"

#include "ArticulateCorpusLayout.h"
#include "PhonemeSegmentFormats.h"
#include "PhonemeSegmentTable.h"
#include "vtkCorpusCheck.h"
#include "vtkCorpusManifest.h"
#include "vtkNew.h"
#include "vtkPhonemeInventory.h"
#include "vtkPhonemeSegmentReader.h"
#include "vtkPhonemeSegmentWriter.h"
#include "vtkScannerCalibration.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

namespace articulate
{
namespace cli
{
namespace
{
// ---------------------------------------------------------------- segments
struct PhonemesOptions
{
  bool Groupings = false;
  std::vector<std::string> Labels;
};

struct SegmentsOptions
{
  std::string Input;
  std::string Output;
  std::string Tier;
  std::string Format;
  std::string OutputFormat;
  bool Raw = false;
  bool ShortTextGrid = false;
  bool UTF16 = false;
};

int FormatCode(const std::string& name, const char* option)
{
  if (name.empty())
  {
    return 0;
  }
  const auto format = SegmentFormatFromName(name);
  if (format == SegmentFormat::Unknown)
  {
    throw CommandError(std::string(option) + " '" + name +
      "' is not one of tsv, textgrid, ctm, htk, festival, sphinx");
  }
  return static_cast<int>(format);
}

void RunSegments(const SegmentsOptions& o)
{
  vtkNew<vtkPhonemeSegmentReader> reader;
  ObserveErrors(reader); // the error line below says it once
  reader->SetFileName(o.Input.c_str());
  reader->SetFormat(FormatCode(o.Format, "--format"));
  reader->SetTierName(o.Tier.c_str());
  reader->SetMapPhonemes(!o.Raw);
  ProgressReporter progress("reading " + o.Input);
  if (IsVerbose())
  {
    progress.Observe(reader);
  }
  reader->Update();
  progress.Finish();
  if (!std::string(reader->GetErrorMessage()).empty())
  {
    throw CommandError(reader->GetErrorMessage());
  }
  vtkTable* table = reader->GetOutput();
  Verbose(std::to_string(table->GetNumberOfRows()) + " segments, format " +
    SegmentFormatName(static_cast<SegmentFormat>(reader->GetDetectedFormat())));
  if (o.Output.empty())
  {
    std::cout << FormatSegments(
      TableToSegments(table), SegmentFormat::TSV);
    return;
  }
  vtkNew<vtkPhonemeSegmentWriter> writer;
  ObserveErrors(writer);
  writer->SetInputData(table);
  writer->SetFileName(o.Output.c_str());
  writer->SetFormat(FormatCode(o.OutputFormat, "--to"));
  writer->SetShortTextGrid(o.ShortTextGrid);
  writer->SetUTF16(o.UTF16);
  writer->Write();
  if (!std::string(writer->GetErrorMessage()).empty())
  {
    throw CommandError(writer->GetErrorMessage());
  }
  Say("wrote " + o.Output + " (" + std::to_string(table->GetNumberOfRows()) + " segments)");
}

// ---------------------------------------------------------------- phonemes
void RunPhonemes(bool groupings, const std::vector<std::string>& labels)
{
  using P = vtkPhonemeInventory;
  if (!labels.empty())
  {
    for (const auto& label : labels)
    {
      const std::string symbol = P::Normalize(label);
      if (symbol.empty())
      {
        throw CommandError("unknown phoneme '" + label + "'");
      }
      Say(label + "\t" + symbol + "\t" + P::GetClass(symbol) + "\t" + P::GetManner(symbol) + "\t" +
        P::GetPlace(symbol));
    }
    return;
  }
  if (groupings)
  {
    vtkSmartPointer<vtkTable> table;
    table.TakeReference(P::NewVisemeGroupingTable());
    Say("scheme\tgroup\tphonemes\tvowel_context");
    for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
    {
      Say(table->GetValue(r, 0).ToString() + "\t" + table->GetValue(r, 1).ToString() + "\t" +
        table->GetValue(r, 2).ToString() + "\t" + table->GetValue(r, 3).ToString());
    }
    return;
  }
  Say("symbol\tclass\tmanner\tplace\tvoiced\trounded\tipa");
  for (int i = 0; i < P::GetNumberOfPhonemes(); ++i)
  {
    const std::string s = P::GetPhoneme(i);
    Say(s + "\t" + P::GetClass(s) + "\t" + P::GetManner(s) + "\t" + P::GetPlace(s) + "\t" +
      (P::IsVoiced(s) ? "1" : "0") + "\t" + (P::IsRounded(s) ? "1" : "0") + "\t" + P::GetIPA(s));
  }
}

// ---------------------------------------------------------------- info
void RunInfo(const std::string& corpus)
{
  vtkNew<vtkCorpusManifest> manifest;
  if (!manifest->Read(layout::Manifest(corpus)))
  {
    throw CommandError(manifest->GetErrorMessage());
  }
  vtkNew<vtkScannerCalibration> calibration;
  const std::string calibrationFile = layout::Calibration(corpus);
  const bool hasCalibration = Exists(calibrationFile);
  if (hasCalibration && !calibration->Read(calibrationFile))
  {
    throw CommandError(calibration->GetErrorMessage());
  }
  int frames = 0;
  for (int i = 0; i < manifest->GetNumberOfSequences(); ++i)
  {
    frames += manifest->GetSequenceNumberOfFrames(i);
  }
  std::ostringstream s;
  s << "corpus '" << manifest->GetName() << "'" << (manifest->GetSimulated() ? " (simulated)" : "")
    << ": " << manifest->GetNumberOfSequences() << " sequences, " << frames << " scan frames at "
    << manifest->GetScanFrameRate() << " Hz, images " << manifest->GetImageSize()[0] << "x"
    << manifest->GetImageSize()[1] << ", units " << manifest->GetUnits()
    << (hasCalibration ? ", calibrated" : ", no calibration.json");
  Say(s.str());
  for (int i = 0; i < manifest->GetNumberOfSequences(); ++i)
  {
    Verbose("  " + manifest->GetSequenceId(i) + "\t" + manifest->GetSequenceKind(i) + "\t" +
      std::to_string(manifest->GetSequenceNumberOfFrames(i)) + " frames\t" +
      manifest->GetSequenceText(i));
  }
  // The folder against the manifest: every problem a line, then one error.
  vtkNew<vtkCorpusCheck> check;
  check->SetCorpus(corpus.c_str());
  ObserveErrors(check);
  const bool ok = check->Run();
  for (int i = 0; i < check->GetNumberOfNotes(); ++i)
  {
    Say("  " + check->GetNote(i));
  }
  for (int i = 0; i < check->GetNumberOfProblems(); ++i)
  {
    std::fprintf(stderr, "articulate: problem: %s\n", check->GetProblem(i).c_str());
  }
  if (!ok)
  {
    throw CommandError(*check->GetErrorMessage() ? std::string(check->GetErrorMessage())
                                                 : corpus + ": " + std::to_string(check->GetNumberOfProblems()) +
          " problem" + (check->GetNumberOfProblems() > 1 ? "s" : "") + " (above)");
  }
}

} // namespace

void AddCoreCommands(CLI::App& app, std::vector<Command>& commands)
{
  auto segments = std::make_shared<SegmentsOptions>();
  auto* seg = app.add_subcommand("segments",
    "Read, check and convert phoneme segment files (TSV, TextGrid, CTM, HTK/Festival .lab, "
    "pocketsphinx -time output)");
  seg->add_option("input", segments->Input, "Segment file to read")->required();
  seg->add_option("-o,--out", segments->Output,
    "File to write (format from its extension); without it, TSV on stdout");
  seg->add_option("--tier", segments->Tier,
    "TextGrid interval tier (default: the first whose name holds 'phone')");
  seg->add_option("--format", segments->Format, "Input format when the name does not say it");
  seg->add_option("--to", segments->OutputFormat, "Output format when the name does not say it");
  seg->add_flag("--raw", segments->Raw, "Keep labels as written (word tiers); default maps to ARPAbet");
  seg->add_flag("--short", segments->ShortTextGrid, "TextGrid output in Praat's short text form");
  seg->add_flag("--utf16", segments->UTF16, "TextGrid output in UTF-16 (as Praat writes non-ASCII)");

  commands.push_back({ seg, [segments] { RunSegments(*segments); } });

  auto phonemes = std::make_shared<PhonemesOptions>();
  auto* phon = app.add_subcommand("phonemes", "List the phoneme inventory, or map labels to it");
  phon->add_flag("--groupings", phonemes->Groupings, "List the viseme groupings of thesis Table 12.1");
  phon->add_option("labels", phonemes->Labels, "Labels (ARPAbet, TIMIT, IPA) to map");

  commands.push_back({ phon, [phonemes] { RunPhonemes(phonemes->Groupings, phonemes->Labels); } });

  auto corpus = std::make_shared<std::string>();
  auto* info = app.add_subcommand("info", "Check and summarize a corpus folder (corpus.json, calibration.json)");
  info->add_option("corpus", *corpus, "Corpus folder")->required();
  commands.push_back({ info, [corpus] { RunInfo(*corpus); } });
}
} // namespace cli
} // namespace articulate
