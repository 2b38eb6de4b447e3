/**
 * @class   vtkTriphoneDatabase
 * @brief   The triphone database of a corpus (thesis chapter 11) as a table, to store beside the model and read back.
 *
 * Input 0: the corpus's coefficient table (vtkCoefficientTableReader). Input
 * 1 (optional): the viseme table (`analysis/visemes.tsv`, or
 * vtkVisemeStarAnalysis's output 0), whose codes index the database. Output:
 * one row a triphone (TriphoneDatabase.h's TriphonesToTable: the sequence,
 * the three phonemes, their frames and times, and their codes where a viseme
 * table is given): every three consecutive phoneme spans of a sequence, the
 * triphones vtkTriphoneSynthesizer chooses from. `articulate triphones`
 * writes it to `model/triphone-database.tsv` with vtkDelimitedTableWriter;
 * vtkTriphoneSynthesizer takes it back on its port 3 and checks that it
 * belongs to the coefficient table.
 */
#ifndef vtkTriphoneDatabase_h
#define vtkTriphoneDatabase_h

#include "ArticulateSynthesisModule.h" // For export macro
#include "vtkTableAlgorithm.h"

#include <string> // For std::string

class ARTICULATESYNTHESIS_EXPORT vtkTriphoneDatabase : public vtkTableAlgorithm
{
public:
  static vtkTriphoneDatabase* New();
  vtkTypeMacro(vtkTriphoneDatabase, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The corpus's coefficient table (port 0) and the viseme table (port 1, optional).
  void SetCoefficientsConnection(vtkAlgorithmOutput* table) { this->SetInputConnection(0, table); }
  void SetVisemeTableConnection(vtkAlgorithmOutput* table) { this->SetInputConnection(1, table); }

  ///@{
  /// After an update: the triphones, and the sequences they come from.
  vtkGetMacro(NumberOfTriphones, int);
  vtkGetMacro(NumberOfSequences, int);
  ///@}

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkTriphoneDatabase();
  ~vtkTriphoneDatabase() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfTriphones = 0;
  int NumberOfSequences = 0;
  std::string ErrorMessage;

private:
  vtkTriphoneDatabase(const vtkTriphoneDatabase&) = delete;
  void operator=(const vtkTriphoneDatabase&) = delete;
};

#endif
