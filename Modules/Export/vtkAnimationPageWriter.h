/**
 * @class   vtkAnimationPageWriter
 * @brief   Writes one self-contained HTML page that plays a .glb animation with its sound in a browser.
 *
 * The page holds everything it needs, so it can be mailed or opened from
 * a disk with no network: the .glb (GLBFile, e.g. vtkGLTFAnimationWriter's)
 * and the audio (AudioFile, optional, WAV) as base64, and three.js with its
 * GLTFLoader inlined from three's npm package (ThreeDirectory; by default
 * `$ARTICULATE_THREE_DIR`, else the installed `share/articulate/three` of
 * the prefix the library lies in, else the build's `npm/node_modules/three`
 * that Utilities/setup.sh installs) as ES modules under an import map. three's
 * own GLTFLoader reads the .glb, so the page also shows that a web engine
 * opens our files. Play/pause, a scrubber and the time; the audio's clock
 * drives the face. Opened, the page shows its state in the element
 * `#status` ("ready: N morph targets, D s" or the error), for people and
 * for the tests (headless Chromium).
 *
 * The file appears whole or not at all. Write() returns false with
 * ErrorMessage (a missing input, a three.js without the files it needs).
 */
#ifndef vtkAnimationPageWriter_h
#define vtkAnimationPageWriter_h

#include "ArticulateExportModule.h" // For export macro
#include "vtkObject.h"

#include <string> // For std::string

class ARTICULATEEXPORT_EXPORT vtkAnimationPageWriter : public vtkObject
{
public:
  static vtkAnimationPageWriter* New();
  vtkTypeMacro(vtkAnimationPageWriter, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The page to write, the .glb it plays and its audio (default empty: silent).
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  vtkSetStdStringFromCharMacro(GLBFile);
  vtkGetCharFromStdStringMacro(GLBFile);
  vtkSetStdStringFromCharMacro(AudioFile);
  vtkGetCharFromStdStringMacro(AudioFile);
  ///@}

  ///@{
  /// The page's title (default "Articulate").
  vtkSetStdStringFromCharMacro(Title);
  vtkGetCharFromStdStringMacro(Title);
  ///@}

  ///@{
  /// three's npm package folder (default empty: see above).
  vtkSetStdStringFromCharMacro(ThreeDirectory);
  vtkGetCharFromStdStringMacro(ThreeDirectory);
  ///@}

  /// Writes the page; false with ErrorMessage.
  bool Write();
  vtkGetCharFromStdStringMacro(ErrorMessage);
  /// The page's size in bytes, last written.
  vtkGetMacro(Size, long long);

protected:
  vtkAnimationPageWriter() = default;
  ~vtkAnimationPageWriter() override = default;

  std::string FileName;
  std::string GLBFile;
  std::string AudioFile;
  std::string Title = "Articulate";
  std::string ThreeDirectory;
  std::string ErrorMessage;
  long long Size = 0;

private:
  vtkAnimationPageWriter(const vtkAnimationPageWriter&) = delete;
  void operator=(const vtkAnimationPageWriter&) = delete;
};

#endif
