// Simulation benchmark: scan frames per second of the virtual scanner at
// 640x480 (the goal: 40 at --level scans on 2 cores), split into its
// parts: articulating the head, rasterizing camera and projector views and
// forming the frame, and writing the frame as compressed .vti.
//
//   ArticulateSimulationBenchmark [FRAMES]
#include "ArticulateAtomicFile.h"
#include "CoarticulationModel.h"
#include "ParametricHead.h"
#include "VirtualScanner.h"
#include "vtkCorpusManifest.h"
#include "vtkCorpusSentences.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkSessionSimulator.h"
#include "vtkSMPTools.h"
#include "vtkXMLImageDataWriter.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace articulate;

int main(int argc, char* argv[])
{
  const int frames = argc > 1 ? std::atoi(argv[1]) : 40;
  const ParametricHead head;
  const auto triangles = Triangulate(head.GetCells());
  const auto geometry = MakeScannerGeometry(640, 480);
  using Clock = std::chrono::steady_clock;
  double articulate = 0, scan = 0, write = 0;
  vtkNew<vtkImageData> image;
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(image);
  writer->SetCompressorTypeToLZ4(); // as vtkSessionSimulator writes them
  writer->EncodeAppendedDataOff();
  for (int f = 0; f < frames; ++f)
  {
    auto t0 = Clock::now();
    Articulation a = GetArticulationTarget(f % 2 ? "AA" : "M").Target;
    const auto moved = head.Articulate(a, 0.0);
    std::vector<Vector3> camera(moved.size());
    for (std::size_t i = 0; i < moved.size(); ++i)
    {
      camera[i] = { moved[i][0], -moved[i][1], 400.0 - moved[i][2] };
    }
    const auto albedo = head.Albedo(0.0);
    auto t1 = Clock::now();
    ScanOptions options;
    options.Seed = static_cast<unsigned>(f);
    const auto frame = SimulateScanFrame(camera, triangles, head.GetRegions(), albedo, geometry, options);
    auto t2 = Clock::now();
    ScanFrameToImage(frame, image);
    writer->SetFileName("/tmp/articulate-bench-frame.vti");
    writer->Write();
    auto t3 = Clock::now();
    articulate += std::chrono::duration<double>(t1 - t0).count();
    scan += std::chrono::duration<double>(t2 - t1).count();
    write += std::chrono::duration<double>(t3 - t2).count();
  }
  std::printf("| part | ms per frame | frames/s |\n|---|---|---|\n");
  std::printf("| articulate head (%zu vertices) | %.2f | %.0f |\n", head.GetRestPoints().size(), 1000 * articulate / frames, frames / articulate);
  std::printf("| scan frame 640x480 (camera + projector raster, shading, noise) | %.2f | %.1f |\n", 1000 * scan / frames, frames / scan);
  std::printf("| write .vti (LZ4) | %.2f | %.1f |\n", 1000 * write / frames, frames / write);
  const double all = articulate + scan + write;
  std::printf("| all, one thread | %.2f | %.1f |\n", 1000 * all / frames, frames / all);

  // The whole session writer (frames in parallel with vtkSMPTools), one
  // Long Sentences A sentence, including speech synthesis and audio.
  vtkNew<vtkSessionSimulator> session;
  session->SetOutputDirectory("/tmp/articulate-bench-session");
  session->SetImageSize(640, 480);
  session->AddSentence("long-a-01", vtkCorpusSentences::GetSentence("long-a", 0));
  const auto t0 = Clock::now();
  if (!session->Write())
  {
    std::fprintf(stderr, "%s\n", session->GetErrorMessage());
    return 1;
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  vtkNew<vtkCorpusManifest> manifest;
  manifest->Read("/tmp/articulate-bench-session/corpus.json");
  const int n = manifest->GetSequenceNumberOfFrames(0);
  std::printf("| session, %s threads (%d frames, speech and audio included) | %.2f | %.1f (%.2fx the scanner's 40 Hz) |\n",
    std::to_string(vtkSMPTools::GetEstimatedNumberOfThreads()).c_str(), n, 1000 * seconds / n, n / seconds, n / seconds / 40.0);
  articulate::RemoveDirectory("/tmp/articulate-bench-session");

  // The same sentence at --level patterns: 5 camera images (PNG) per 3D
  // frame, each of the face at its own time, and a truth frame.
  vtkNew<vtkSessionSimulator> patterns;
  patterns->SetOutputDirectory("/tmp/articulate-bench-patterns");
  patterns->SetImageSize(640, 480);
  patterns->SetLevelToPatterns();
  patterns->AddSentence("long-a-01", vtkCorpusSentences::GetSentence("long-a", 0));
  const auto p0 = Clock::now();
  if (!patterns->Write())
  {
    std::fprintf(stderr, "%s\n", patterns->GetErrorMessage());
    return 1;
  }
  const double patternSeconds = std::chrono::duration<double>(Clock::now() - p0).count();
  std::printf("| session --level patterns, %s threads (%d 3D frames = %d camera images + truth) | %.2f | %.1f 3D frames/s, "
              "%.0f images/s (goal 10 and 50) |\n",
    std::to_string(vtkSMPTools::GetEstimatedNumberOfThreads()).c_str(), n, 5 * n + 2, 1000 * patternSeconds / n,
    n / patternSeconds, (5 * n + 2) / patternSeconds);
  articulate::RemoveDirectory("/tmp/articulate-bench-patterns");
  return 0;
}
