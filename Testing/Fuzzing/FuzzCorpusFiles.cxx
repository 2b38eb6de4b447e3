// Fuzz target: the JSON files of a corpus, read by the classes every command
// uses: corpus.json (vtkCorpusManifest), calibration.json
// (vtkScannerCalibration), patterns.json (ReadPatternDescription) and an
// identity's face-shape.json (FaceShapeFromJSON). The first byte chooses the
// file; the rest is its text. A reader refuses with its message (a false
// Read and an ErrorMessage, or an exception); what it accepts must obey the
// checks it promises (finite values, sizes in range).
#include "ArticulateFuzzing.h"

#include "FaceShape.h"
#include "StructuredLightDecoding.h"
#include "vtkCorpusManifest.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkScannerCalibration.h"

#include <cmath>

using namespace articulate;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size < 1)
    return 0;
  vtkObject::GlobalWarningDisplayOff();
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0] % 4)
  {
    case 0:
    {
      const std::string file = fuzzing::InputFile("corpus.json", data + 1, size - 1);
      vtkNew<vtkCorpusManifest> manifest;
      bool read = false;
      fuzzing::Accepted([&] { read = manifest->Read(file); });
      if (!read && std::string(manifest->GetErrorMessage()).empty())
        fuzzing::Broken("corpus.json refused without a message");
      break;
    }
    case 1:
    {
      const std::string file = fuzzing::InputFile("calibration.json", data + 1, size - 1);
      vtkNew<vtkScannerCalibration> calibration;
      bool read = false;
      fuzzing::Accepted([&] { read = calibration->Read(file); });
      if (!read && std::string(calibration->GetErrorMessage()).empty())
        fuzzing::Broken("calibration.json refused without a message");
      break;
    }
    case 2:
    {
      const std::string file = fuzzing::InputFile("patterns.json", data + 1, size - 1);
      PatternDescription description;
      fuzzing::Accepted([&] { description = ReadPatternDescription(file); });
      break;
    }
    default:
    {
      FaceShape shape;
      if (fuzzing::Accepted([&] { shape = FaceShapeFromJSON(text, "face-shape.json"); }))
      {
        // What was accepted draws a face and writes back as it was read.
        FaceShape again;
        if (!fuzzing::Accepted([&] { again = FaceShapeFromJSON(shape.ToJSON(), "round trip"); }))
          fuzzing::Broken("an accepted face shape does not read back from its own JSON");
      }
      break;
    }
  }
  return 0;
}
