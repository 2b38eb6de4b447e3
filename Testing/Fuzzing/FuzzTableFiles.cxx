// Fuzz target: the toolkit's tab-separated files: any table (ParseTSV), a
// sequence's labels.tsv (ReadFrameLabels) and a coefficient table
// (vtkCoefficientTableReader, as `articulate analyze` and `synthesize` read
// it). The first byte chooses; the rest is the file.
#include "ArticulateFuzzing.h"

#include "ArticulateFrameLabels.h"
#include "ArticulateTSV.h"
#include "vtkCoefficientTableReader.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkTable.h"

using namespace articulate;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size < 1)
    return 0;
  vtkObject::GlobalWarningDisplayOff();
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0] % 3)
  {
    case 0:
    {
      TSVTable table;
      if (fuzzing::Accepted([&] { table = ParseTSV(text, "table.tsv"); }))
      {
        if (table.Rows.size() != table.Lines.size())
          fuzzing::Broken("rows and their line numbers differ in count");
        for (const auto& row : table.Rows)
          if (row.size() != table.Header.size())
            fuzzing::Broken("an accepted row has another number of cells than the header");
      }
      break;
    }
    case 1:
    {
      const std::string file = fuzzing::InputFile("labels.tsv", data + 1, size - 1);
      vtkNew<vtkTable> table;
      fuzzing::Accepted([&] { ReadFrameLabels(file, table); });
      break;
    }
    default:
    {
      const std::string file = fuzzing::InputFile("coefficients.tsv", data + 1, size - 1);
      vtkNew<vtkCoefficientTableReader> reader;
      reader->SetFileName(file.c_str());
      fuzzing::Accepted([&] { reader->Update(); });
      break;
    }
  }
  return 0;
}
