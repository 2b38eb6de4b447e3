// Fuzz target: Middlebury `.flo` flow files (ReadFlo, as `articulate flow`
// and the benchmarks read them). What is accepted has as many vectors as
// cells, and writes back to the same bytes' meaning.
#include "ArticulateFuzzing.h"

#include "OpticalFlowEstimation.h"

#include <cstring>

using namespace articulate;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string file = fuzzing::InputFile("flow.flo", data, size);
  FlowField flow;
  if (!fuzzing::Accepted([&] { flow = ReadFlo(file); }))
    return 0;
  const std::size_t cells = static_cast<std::size_t>(flow.Width) * flow.Height;
  if (flow.Width < 1 || flow.Height < 1 || flow.U.size() != cells || flow.V.size() != cells)
    fuzzing::Broken("an accepted flow has the wrong number of vectors");
  const std::string copy = fuzzing::ScratchFolder() + "/again.flo";
  WriteFlo(copy, flow);
  const FlowField again = ReadFlo(copy);
  if (again.Width != flow.Width || again.Height != flow.Height ||
    std::memcmp(again.U.data(), flow.U.data(), cells * sizeof(flow.U[0])) != 0 ||
    std::memcmp(again.V.data(), flow.V.data(), cells * sizeof(flow.V[0])) != 0)
    fuzzing::Broken("a flow read, written and read again changed");
  return 0;
}
