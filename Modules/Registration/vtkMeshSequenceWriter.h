/**
 * @class   vtkMeshSequenceWriter
 * @brief   Writes every time step of a mesh series as VTK XML files and a ParaView collection.
 *
 * The input is a vtkPolyData algorithm publishing TIME_STEPS (such as
 * vtkCorrespondenceResampler's registered meshes, or vtkModelReconstruction
 * of a synthesized trajectory). Write() asks for each time step in turn,
 * from StartTimeStep outwards (s, s+1 .. last, then s-1 .. 0: the order in
 * which vtkMultistageFlow's induction costs one step a frame), and writes `DIRECTORY/frames/frame_NNNNN.vtp` and
 * `DIRECTORY/frames.pvd` (each frame's time; ParaView plays it), the layout
 * of the registered meshes. Format PLY or OBJ writes `frame_NNNNN.ply`
 * (binary, with the texture as vertex colours) or `.obj` instead, for tools
 * that read a numbered series of meshes (Blender's importers, MeshLab),
 * and `DIRECTORY/frames.tsv` (`time<TAB>file`) for their times. The frames are written into a temporary folder
 * and moved into place when all are there; a `frames` folder the toolkit did
 * not write is refused unless Force is on. Each frame gets its time as the
 * field array `Time`; VTP files are appended raw binary, LZ4-compressed.
 */
#ifndef vtkMeshSequenceWriter_h
#define vtkMeshSequenceWriter_h

#include "ArticulateRegistrationModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // For std::string

class ARTICULATEREGISTRATION_EXPORT vtkMeshSequenceWriter : public vtkPolyDataAlgorithm
{
public:
  static vtkMeshSequenceWriter* New();
  vtkTypeMacro(vtkMeshSequenceWriter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The folder that receives frames.pvd and frames/.
  vtkSetStdStringFromCharMacro(Directory);
  vtkGetCharFromStdStringMacro(Directory);
  ///@}

  ///@{
  /// The frames' format: VTP (default, with frames.pvd), PLY or OBJ (with frames.tsv).
  enum FormatType
  {
    VTP = 0,
    PLY = 1,
    OBJ = 2
  };
  vtkSetClampMacro(Format, int, VTP, OBJ);
  vtkGetMacro(Format, int);
  ///@}

  ///@{
  /// The first time step written, the others outwards from it (default 0: in order).
  vtkSetClampMacro(StartTimeStep, int, 0, VTK_INT_MAX);
  vtkGetMacro(StartTimeStep, int);
  ///@}

  ///@{
  /// Replace a frames folder the toolkit did not write (default off).
  vtkSetMacro(Force, bool);
  vtkGetMacro(Force, bool);
  vtkBooleanMacro(Force, bool);
  ///@}

  /// Writes every time step; false with ErrorMessage. Progress events.
  bool Write();

  /// After Write: the frames written.
  vtkGetMacro(NumberOfFrames, int);

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkMeshSequenceWriter();
  ~vtkMeshSequenceWriter() override = default;

  std::string Directory;
  bool Force = false;
  int Format = VTP;
  int StartTimeStep = 0;
  int NumberOfFrames = 0;
  std::string ErrorMessage;

private:
  vtkMeshSequenceWriter(const vtkMeshSequenceWriter&) = delete;
  void operator=(const vtkMeshSequenceWriter&) = delete;
};

#endif
