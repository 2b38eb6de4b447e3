#include "ArticulateFrameLabels.h"

#include "ArticulateArrayNames.h"
#include "ArticulateTSV.h"
#include "PhonemeSegmentFormats.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPhonemeInventory.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace articulate
{
namespace
{
double Number(const TSVTable& t, std::size_t r, const std::string& column, const std::string& file)
{
  const std::string& text = t.Get(r, column);
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value))
  {
    throw std::runtime_error(file + ":" + std::to_string(t.Lines[r]) + ": " + column + " '" + text.substr(0, 40) +
      "' is not a number");
  }
  return value;
}
} // namespace

void ReadFrameLabels(const std::string& fileName, vtkTable* table)
{
  const TSVTable t = ParseTSV(ReadFileBytes(fileName), fileName);
  for (const char* column : { "frame", "time", "phoneme", "is_viseme", "kept" })
  {
    if (t.Column(column) < 0)
    {
      throw std::runtime_error(fileName + ": no column '" + column + "' (frame time phoneme is_viseme kept)");
    }
  }
  vtkNew<vtkIntArray> frame, isViseme, kept;
  vtkNew<vtkDoubleArray> time;
  vtkNew<vtkStringArray> phoneme;
  frame->SetName(names::Frame);
  time->SetName(names::Time);
  phoneme->SetName(names::Phoneme);
  isViseme->SetName(names::IsViseme);
  kept->SetName("Kept");
  for (std::size_t r = 0; r < t.Rows.size(); ++r)
  {
    const double f = Number(t, r, "frame", fileName);
    if (f != static_cast<double>(r))
    {
      throw std::runtime_error(fileName + ":" + std::to_string(t.Lines[r]) + ": frame " + t.Get(r, "frame") +
        " where frame " + std::to_string(r) + " was expected (one row per frame, in order)");
    }
    const std::string label = vtkPhonemeInventory::Normalize(t.Get(r, "phoneme"));
    if (label.empty())
    {
      throw std::runtime_error(fileName + ":" + std::to_string(t.Lines[r]) + ": unknown phoneme '" +
        t.Get(r, "phoneme").substr(0, 40) + "'");
    }
    frame->InsertNextValue(static_cast<int>(f));
    time->InsertNextValue(Number(t, r, "time", fileName));
    phoneme->InsertNextValue(label);
    isViseme->InsertNextValue(Number(t, r, "is_viseme", fileName) != 0);
    kept->InsertNextValue(Number(t, r, "kept", fileName) != 0);
  }
  table->Initialize();
  table->AddColumn(frame);
  table->AddColumn(time);
  table->AddColumn(phoneme);
  table->AddColumn(isViseme);
  table->AddColumn(kept);
}
} // namespace articulate
