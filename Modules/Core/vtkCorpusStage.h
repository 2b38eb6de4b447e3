/**
 * @class   vtkCorpusStage
 * @brief   What every corpus-level stage shares: the corpus folder and its messages.
 *
 * The classes that run a stage over a whole corpus (vtkCorpusDecoding,
 * vtkCorpusPreprocessing, vtkCorpusRegistration, vtkCorpusLabeling,
 * vtkCorpusModel, vtkCorpusAnalysis, vtkCorpusTriphones, vtkCorpusCheck)
 * take the corpus folder and, after their Run(), report three kinds of
 * message, so that a command, a C++ integrator and a Python script read them
 * the same way:
 * - ErrorMessage: why the last run failed (one line, empty after a success);
 * - warnings: what the user should hear ("ID: dropped frame N: reason");
 * - notes: what the user may want to know (a sequence skipped, and why).
 * The lists are cleared at the start of each run.
 */
#ifndef vtkCorpusStage_h
#define vtkCorpusStage_h

#include "ArticulateCoreModule.h" // For export macro
#include "vtkObject.h"

#include <string> // For std::string
#include <vector> // For std::vector

class ARTICULATECORE_EXPORT vtkCorpusStage : public vtkObject
{
public:
  vtkTypeMacro(vtkCorpusStage, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The corpus folder (corpus.json and the stages' folders).
  vtkSetStdStringFromCharMacro(Corpus);
  vtkGetCharFromStdStringMacro(Corpus);
  ///@}

  ///@{
  /// After a run: its warnings and notes, one line each.
  int GetNumberOfWarnings() const { return static_cast<int>(this->Warnings.size()); }
  std::string GetWarning(int i) const { return this->Warnings.at(static_cast<std::size_t>(i)); }
  int GetNumberOfNotes() const { return static_cast<int>(this->Notes.size()); }
  std::string GetNote(int i) const { return this->Notes.at(static_cast<std::size_t>(i)); }
  ///@}

  /// "reason" of the last failure, empty after a success.
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkCorpusStage() = default;
  ~vtkCorpusStage() override = default;

  std::string Corpus;
  std::vector<std::string> Warnings;
  std::vector<std::string> Notes;
  std::string ErrorMessage;

private:
  vtkCorpusStage(const vtkCorpusStage&) = delete;
  void operator=(const vtkCorpusStage&) = delete;
};

#endif
