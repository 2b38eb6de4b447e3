// Core benchmarks: reading phoneme segment files. Inputs are generated
// here (a long TextGrid, as a whole corpus session's alignment would be) and
// written to the temporary folder, so the peer script can read the same files.
#include "PhonemeSegmentFormats.h"
#include "vtkPhonemeSegmentReader.h"

#include "vtkNew.h"
#include "vtkTable.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace
{
std::vector<articulate::PhonemeSegment> MakeSegments(int count)
{
  const char* labels[] = { "SIL", "DH", "AH0", "K", "AE1", "T", "S", "AE1", "T", "M", "AA1", "IY0" };
  std::vector<articulate::PhonemeSegment> segments;
  double t = 0.0;
  for (int i = 0; i < count; ++i)
  {
    articulate::PhonemeSegment s;
    s.Start = t;
    t += 0.03 + 0.011 * (i % 7);
    s.End = t;
    s.Label = labels[i % 12];
    segments.push_back(s);
  }
  return segments;
}

std::string Folder()
{
  const char* dir = std::getenv("ARTICULATE_BENCHMARK_DIR");
  return dir ? dir : "/tmp";
}

std::string WriteInput(int count, articulate::SegmentFormat format, const std::string& extension)
{
  const std::string path =
    Folder() + "/articulate-bench-" + std::to_string(count) + extension;
  std::ofstream(path, std::ios::binary) << articulate::FormatSegments(MakeSegments(count), format);
  return path;
}

void ReadFile(benchmark::State& state, articulate::SegmentFormat format, const std::string& extension)
{
  const int count = static_cast<int>(state.range(0));
  const std::string path = WriteInput(count, format, extension);
  vtkNew<vtkPhonemeSegmentReader> reader;
  reader->SetFileName(path.c_str());
  for (auto _ : state)
  {
    reader->Modified();
    reader->Update();
    if (reader->GetOutput()->GetNumberOfRows() != count)
    {
      state.SkipWithError(reader->GetErrorMessage());
      break;
    }
  }
  state.SetItemsProcessed(state.iterations() * count);
  state.counters["intervals"] = count;
}

void BM_ReadTextGrid(benchmark::State& state)
{
  ReadFile(state, articulate::SegmentFormat::TextGrid, ".TextGrid");
}

void BM_ReadTSV(benchmark::State& state)
{
  ReadFile(state, articulate::SegmentFormat::TSV, ".tsv");
}
} // namespace

BENCHMARK(BM_ReadTextGrid)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadTSV)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
