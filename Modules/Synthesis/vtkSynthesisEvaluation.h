/**
 * @class   vtkSynthesisEvaluation
 * @brief   Leave-one-sentence-out evaluation of a corpus's synthesis: LVE of the triphone method and its two baselines (SynthesisEvaluation.h).
 *
 * Reads the corpus's model (`model.vtp`, `coefficients.tsv`) and analysis
 * (`visemes.tsv`), holds out every Step-th sequence (default 1: each) and
 * synthesizes it from the others with its own timing at the corpus's scan
 * frame rate; compares at the lip vertices: LipVertices when set (e.g. the
 * simulated actor's lips, whose correspondence is exact), else the
 * NumberOfLipVertices (default 9) vertices Analysis picks from the model
 * (SelectLipVertices, thesis 10.1.1). The recording compared with is, by
 * default (Reference PROJECTED), the recording projected into the model, so
 * the figures measure the synthesis, not the registration or the model; with
 * REGISTERED it is the registered recording itself (its unflagged frames,
 * the vertices the registration found), which adds the model's
 * reconstruction error. CorpusDivisor reduces the database as thesis 13.4
 * does.
 */
#ifndef vtkSynthesisEvaluation_h
#define vtkSynthesisEvaluation_h

#include "ArticulateSynthesisModule.h" // For export macro
#include "vtkObject.h"

#include "SynthesisEvaluation.h" // For articulate::synthesis::LipReference

#include <string> // For std::string
#include <vector> // For std::vector

class ARTICULATESYNTHESIS_EXPORT vtkSynthesisEvaluation : public vtkObject
{
public:
  static vtkSynthesisEvaluation* New();
  vtkTypeMacro(vtkSynthesisEvaluation, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MethodType
  {
    TRIPHONE = 0,
    PCA = 1,
    AVERAGE = 2
  };

  enum ReferenceType
  {
    PROJECTED = 0,
    REGISTERED = 1
  };

  ///@{
  /// What the syntheses are compared with (default PROJECTED).
  vtkSetClampMacro(Reference, int, PROJECTED, REGISTERED);
  vtkGetMacro(Reference, int);
  ///@}

#ifndef __VTK_WRAP__
  /// C++: any other reference (e.g. the simulator's truth, Simulation's
  /// TruthLipReference), used instead of Reference; empty to go back to it.
  void SetReferenceFunction(const articulate::synthesis::LipReference& reference) { this->ReferenceFunction = reference; }
#endif

  ///@{
  /// The corpus, and its model and analysis folders (default empty: CORPUS/model, CORPUS/analysis).
  vtkSetStdStringFromCharMacro(Corpus);
  vtkGetCharFromStdStringMacro(Corpus);
  vtkSetStdStringFromCharMacro(ModelDirectory);
  vtkGetCharFromStdStringMacro(ModelDirectory);
  vtkSetStdStringFromCharMacro(AnalysisDirectory);
  vtkGetCharFromStdStringMacro(AnalysisDirectory);
  ///@}

  ///@{
  /// Every Step-th sequence is held out (default 1); the lip vertices compared.
  vtkSetClampMacro(Step, int, 1, 100000);
  vtkGetMacro(Step, int);
  vtkSetClampMacro(NumberOfLipVertices, int, 1, 1000);
  vtkGetMacro(NumberOfLipVertices, int);
  void SetLipVertices(const std::vector<long long>& vertices) { this->LipVertices = vertices; }
  ///@}

  ///@{
  /// Of the sequences not held out, every CorpusDivisor-th is the database
  /// (default 1: all; thesis 13.4 halves the corpus three times: 2, 4, 8),
  /// the codes and the PCA rule's distances staying those of all of them.
  vtkSetClampMacro(CorpusDivisor, int, 1, 100000);
  vtkGetMacro(CorpusDivisor, int);
  /// The two triphone methods' concatenation cost (vtkTriphoneSynthesizer::TANGENT, the default, ...).
  vtkSetClampMacro(ConcatenationCost, int, 0, 3);
  vtkGetMacro(ConcatenationCost, int);
  ///@}

  bool Run();
  vtkGetCharFromStdStringMacro(ErrorMessage);

  ///@{
  /// After Run, per method (TRIPHONE, PCA, AVERAGE): mm, and seconds for all held-out sentences.
  double GetLVE(int method) const;
  double GetMeanVertexError(int method) const;
  double GetSeconds(int method) const;
  vtkGetMacro(NumberOfHeldOut, int);
  vtkGetMacro(NumberOfFrames, long long);
  ///@}

protected:
  vtkSynthesisEvaluation() = default;
  ~vtkSynthesisEvaluation() override = default;

  std::string Corpus;
  std::string ModelDirectory;
  std::string AnalysisDirectory;
  int Step = 1;
  int NumberOfLipVertices = 9;
  int CorpusDivisor = 1;
  int ConcatenationCost = 0;
  int Reference = PROJECTED;
  articulate::synthesis::LipReference ReferenceFunction;
  std::vector<long long> LipVertices;
  std::string ErrorMessage;
  double LVE[3] = { 0, 0, 0 };
  double MeanVertexError[3] = { 0, 0, 0 };
  double Seconds[3] = { 0, 0, 0 };
  int NumberOfHeldOut = 0;
  long long NumberOfFrames = 0;

private:
  vtkSynthesisEvaluation(const vtkSynthesisEvaluation&) = delete;
  void operator=(const vtkSynthesisEvaluation&) = delete;
};

#endif
