/**
 * @class   vtkSimulatedHeads
 * @brief   Writes the neutral heads of many simulated people, in correspondence: what `articulate heads` runs.
 *
 * The stand-in for the thesis's database of head scans (chapter 9): each
 * head is vtkParametricHeadSource with the face shape drawn from the seed
 * Seed + i (FaceShape.h), so the same seeds give the same people. Written to
 * OutputDirectory as `head-NNN.vtp` (NNN from 001), each with the shape it
 * was drawn with (`head-NNN.face-shape.json`, readable back as a FaceShape),
 * and once `landmarks.json`, the landmark map all heads share (they are in
 * correspondence: vertex k is the same point of every face). The folder
 * appears whole or not at all; an existing folder the toolkit did not write
 * is refused unless Force.
 */
#ifndef vtkSimulatedHeads_h
#define vtkSimulatedHeads_h

#include "ArticulateSimulationModule.h" // For export macro
#include "vtkObject.h"

#include <string> // For std::string

class ARTICULATESIMULATION_EXPORT vtkSimulatedHeads : public vtkObject
{
public:
  static vtkSimulatedHeads* New();
  vtkTypeMacro(vtkSimulatedHeads, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The folder to write.
  vtkSetStdStringFromCharMacro(OutputDirectory);
  vtkGetCharFromStdStringMacro(OutputDirectory);

  /// How many people (default 20).
  vtkSetClampMacro(NumberOfHeads, int, 1, 100000);
  vtkGetMacro(NumberOfHeads, int);

  /// The first person's seed (default 1000; the simulator's sessions use small seeds).
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);

  /// Replace an existing folder the toolkit did not write (default off).
  vtkSetMacro(Force, bool);
  vtkGetMacro(Force, bool);
  vtkBooleanMacro(Force, bool);

  /// Writes; false with ErrorMessage. ProgressEvent per head.
  bool Write();

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkSimulatedHeads() = default;
  ~vtkSimulatedHeads() override = default;

  std::string OutputDirectory;
  int NumberOfHeads = 20;
  unsigned int Seed = 1000;
  bool Force = false;
  std::string ErrorMessage;

private:
  vtkSimulatedHeads(const vtkSimulatedHeads&) = delete;
  void operator=(const vtkSimulatedHeads&) = delete;
};

#endif
