/**
 * @class   vtkCorpusTriphones
 * @brief   Stores a corpus's triphone database beside its model: what `articulate triphones` runs.
 *
 * Reads the model folder's coefficient table (default `CORPUS/model`) and,
 * where the corpus is analyzed, the viseme table (default `CORPUS/analysis`)
 * for the codes; vtkTriphoneDatabase makes the table and vtkDelimitedTableWriter
 * writes it atomically to OutputFileName (default
 * `MODEL/triphone-database.tsv`, which vtkUtteranceSynthesis then uses). The
 * output may not be one of the inputs.
 */
#ifndef vtkCorpusTriphones_h
#define vtkCorpusTriphones_h

#include "ArticulateSynthesisModule.h" // For export macro
#include "vtkCorpusStage.h"

#include <string> // For std::string

class ARTICULATESYNTHESIS_EXPORT vtkCorpusTriphones : public vtkCorpusStage
{
public:
  static vtkCorpusTriphones* New();
  vtkTypeMacro(vtkCorpusTriphones, vtkCorpusStage);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The corpus's model and analysis folders (default empty: CORPUS/model,
  /// CORPUS/analysis), and the file to write (default empty: MODEL/triphone-database.tsv).
  vtkSetStdStringFromCharMacro(ModelDirectory);
  vtkGetCharFromStdStringMacro(ModelDirectory);
  vtkSetStdStringFromCharMacro(AnalysisDirectory);
  vtkGetCharFromStdStringMacro(AnalysisDirectory);
  vtkSetStdStringFromCharMacro(OutputFileName);
  vtkGetCharFromStdStringMacro(OutputFileName);
  ///@}

  /// Builds and writes; false with ErrorMessage.
  bool Run();

  ///@{
  /// After Run: the file written, the triphones and their sequences, and the
  /// viseme table whose codes index them (empty: the corpus is not analyzed).
  vtkGetCharFromStdStringMacro(WrittenFile);
  vtkGetMacro(NumberOfTriphones, int);
  vtkGetMacro(NumberOfSequences, int);
  vtkGetCharFromStdStringMacro(CodesFile);
  ///@}

protected:
  vtkCorpusTriphones() = default;
  ~vtkCorpusTriphones() override = default;

  std::string ModelDirectory;
  std::string AnalysisDirectory;
  std::string OutputFileName;
  std::string WrittenFile;
  std::string CodesFile;
  int NumberOfTriphones = 0;
  int NumberOfSequences = 0;

private:
  vtkCorpusTriphones(const vtkCorpusTriphones&) = delete;
  void operator=(const vtkCorpusTriphones&) = delete;
};

#endif
