/**
 * @class   vtkSpeechSynthesizer
 * @brief   Speaks a text with espeak-ng and gives its phoneme timing.
 *
 * For new sentences (thesis chapter 11) and for simulated sessions: the
 * synthesizer's own phoneme events give the segments, so no recognition is
 * needed. Synthesize() makes the audio; GetPhonemes()/GetWords() are tables
 * as vtkPhonemeSegmentReader makes them (Start, End, Phoneme).
 */
#ifndef vtkSpeechSynthesizer_h
#define vtkSpeechSynthesizer_h

#include "ArticulateSpeechModule.h" // For export macro
#include "vtkObject.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class vtkTable;

class ARTICULATESPEECH_EXPORT vtkSpeechSynthesizer : public vtkObject
{
public:
  static vtkSpeechSynthesizer* New();
  vtkTypeMacro(vtkSpeechSynthesizer, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The text to speak.
  vtkSetStdStringFromCharMacro(Text);
  vtkGetCharFromStdStringMacro(Text);
  ///@}

  ///@{
  /// espeak-ng voice (default "en-us").
  vtkSetStdStringFromCharMacro(Voice);
  vtkGetCharFromStdStringMacro(Voice);
  ///@}

  ///@{
  /// Speaking rate in words per minute, 80-450 (default 175).
  vtkSetClampMacro(WordsPerMinute, int, 80, 450);
  vtkGetMacro(WordsPerMinute, int);
  ///@}

  /// Speaks the text; false with ErrorMessage on failure.
  bool Synthesize();

  /// Writes the audio (.wav, .flac, .ogg) atomically; false with ErrorMessage.
  bool WriteAudio(const std::string& fileName);

  /// Phonemes and words of the last synthesis (empty tables before).
  vtkTable* GetPhonemes();
  vtkTable* GetWords();

  /// Duration and sample rate of the last synthesis.
  double GetDuration() const;
  double GetSampleRate() const;

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkSpeechSynthesizer();
  ~vtkSpeechSynthesizer() override;

  std::string Text;
  std::string Voice = "en-us";
  int WordsPerMinute = 175;
  std::string ErrorMessage;

private:
  vtkSpeechSynthesizer(const vtkSpeechSynthesizer&) = delete;
  void operator=(const vtkSpeechSynthesizer&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
