/**
 * @class   vtkCorpusCheck
 * @brief   Checks a corpus folder against its manifest: every sequence there, its frames all present and of the image size, the calibration of the same camera.
 *
 * What `articulate info` runs. For each sequence of `corpus.json`: its
 * folder exists; its `scans.pvd` lists as many frames as the manifest says,
 * each file is there, and the first frame has the manifest's image size; a
 * sequence not decoded yet (camera images, `patterns/patterns.json`, and no
 * scans) is noted, not an error; one with neither is. `calibration.json`,
 * when there, has the manifest's image size as its camera size. Run()
 * returns false when anything is wrong; the problems are listed, one line
 * each, naming the file.
 */
#ifndef vtkCorpusCheck_h
#define vtkCorpusCheck_h

#include "ArticulateAcquisitionModule.h" // For export macro
#include "vtkCorpusStage.h"

#include <string> // For std::string
#include <vector> // For std::vector

class ARTICULATEACQUISITION_EXPORT vtkCorpusCheck : public vtkCorpusStage
{
public:
  static vtkCorpusCheck* New();
  vtkTypeMacro(vtkCorpusCheck, vtkCorpusStage);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Checks; false when a problem was found (or the manifest does not read: ErrorMessage).
  bool Run();

  ///@{
  /// After Run: the problems, one line each (the notes: sequences not decoded yet).
  int GetNumberOfProblems() const { return static_cast<int>(this->Problems.size()); }
  std::string GetProblem(int i) const { return this->Problems.at(static_cast<std::size_t>(i)); }
  ///@}

protected:
  vtkCorpusCheck() = default;
  ~vtkCorpusCheck() override = default;

  std::vector<std::string> Problems;

private:
  vtkCorpusCheck(const vtkCorpusCheck&) = delete;
  void operator=(const vtkCorpusCheck&) = delete;
};

#endif
