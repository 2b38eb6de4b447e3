// The Core mechanisms that keep a user's data safe and bad files out:
// outputs checked against inputs, folder outputs replaced only when the
// toolkit wrote them and only once the new one is complete, PNG files checked
// before a reader sees them, and .pvd collections read strictly.
#include "ArticulateAtomicFile.h"
#include "ArticulateCollectionFile.h"
#include "ArticulateImageFiles.h"
#include "ArticulateProvenance.h"
#include "ArticulateTestCheck.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkUnsignedCharArray.h"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include <unistd.h>
#include <utime.h>
#include <sys/wait.h>

using articulate_test::ErrorOf;

namespace
{
void Write(const std::string& file, const std::string& text)
{
  std::ofstream(file, std::ios::binary) << text;
}

std::string Read(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

} // namespace

int TestOutputFolders(int, char*[])
{
  using namespace articulate;
  int failures = 0;
  const std::string root = articulate_test::Output("output-folders");
  RemoveDirectory(root);
  MakeDirectories(root + "/inputs/frames");
  Write(root + "/inputs/frames/a.vti", "frame");
  Write(root + "/inputs/audio.wav", "audio");

  // An output that is an input, or a folder holding one, is refused; through
  // "..", "." and a symbolic link too; other outputs pass.
  const std::vector<std::string> inputs{ root + "/inputs/frames/a.vti", root + "/inputs/audio.wav", "" };
  ARTICULATE_CHECK(failures, ErrorOf([&] { CheckOutputAgainstInputs(root + "/inputs/audio.wav", inputs); }).find("is the input") != std::string::npos, "same file");
  ARTICULATE_CHECK(failures, ErrorOf([&] { CheckOutputAgainstInputs(root + "/inputs/frames/../audio.wav", inputs); }).find("is the input") != std::string::npos, "through ..");
  ARTICULATE_CHECK(failures, ErrorOf([&] { CheckOutputAgainstInputs(root + "/inputs/frames", inputs); }).find("holding the input") != std::string::npos, "a folder holding an input");
  ARTICULATE_CHECK(failures, ErrorOf([&] { CheckOutputAgainstInputs(root, inputs); }).find("holding the input") != std::string::npos, "an ancestor");
  ARTICULATE_CHECK(failures, ::symlink((root + "/inputs").c_str(), (root + "/link").c_str()) == 0, "symlink");
  ARTICULATE_CHECK(failures, ErrorOf([&] { CheckOutputAgainstInputs(root + "/link/audio.wav", inputs); }).find("is the input") != std::string::npos, "through a symbolic link");
  ARTICULATE_CHECK(failures, ErrorOf([&] { CheckOutputAgainstInputs(root + "/inputs/frames-2", inputs); }).empty(), "a sibling whose name starts alike");
  ARTICULATE_CHECK(failures, ErrorOf([&] { CheckOutputAgainstInputs(root + "/new/out.tsv", inputs); }).empty(), "a new output");
  // A .pvd output stands for its frame folder too: `inputs/frames.pvd` would
  // fill `inputs/frames`, which holds an input.
  ARTICULATE_CHECK(failures, ErrorOf([&] { CheckOutputAgainstInputs(root + "/inputs/frames.pvd", inputs); }).find("holding the input") != std::string::npos, "a .pvd whose frame folder holds an input");
  ARTICULATE_CHECK(failures, ErrorOf([&] { CheckOutputAgainstInputs(root + "/inputs/other.pvd", inputs); }).empty(), "a .pvd beside the inputs");
  ARTICULATE_CHECK(failures, HasExtension("a/b.pvd", ".pvd") && !HasExtension(".pvd", ".pvd") && !HasExtension("a/b.vti", ".pvd") &&
      !HasExtension("pvd", ".pvd"), "HasExtension");

  // Folders: absent, empty and marked ones may be replaced; a user's may not
  // (unless forced), nor a file.
  MakeDirectories(root + "/empty");
  MakeDirectories(root + "/mine");
  Write(root + "/mine/notes.txt", "mine");
  MakeOutputFolder(root + "/ours", "test");
  ARTICULATE_CHECK(failures, IsOutputFolder(root + "/ours") && !IsOutputFolder(root + "/mine"), "the mark");
  // A corpus of an earlier version: its stage folders had no mark.
  MakeDirectories(root + "/corpus/sequences/s1/scans");
  MakeDirectories(root + "/corpus/notes");
  Write(root + "/corpus/corpus.json", "{}");
  ARTICULATE_CHECK(failures, IsOutputFolder(root + "/corpus/sequences/s1") && IsOutputFolder(root + "/corpus/sequences/s1/scans") &&
      !IsOutputFolder(root + "/corpus/sequences") && !IsOutputFolder(root + "/corpus/notes") && !IsOutputFolder(root + "/corpus"),
    "a corpus's stage folders are the toolkit's, its other folders not");
  for (const char* ok : { "/absent", "/empty", "/ours" })
  {
    ARTICULATE_CHECK(failures, ErrorOf([&] { CheckReplaceableFolder(root + ok, false); }).empty(), ok);
  }
  ARTICULATE_CHECK(failures, ErrorOf([&] { CheckReplaceableFolder(root + "/mine", false); }).find("was not written by articulate") != std::string::npos, "a user's folder");
  ARTICULATE_CHECK(failures, ErrorOf([&] { CheckReplaceableFolder(root + "/mine", true); }).empty(), "forced");
  ARTICULATE_CHECK(failures, ErrorOf([&] { CheckReplaceableFolder(root + "/inputs/audio.wav", true); }).find("not a folder") != std::string::npos, "a file");

  // A temporary folder replaces the old one only on Commit; without Commit it
  // leaves nothing, and the old one is untouched.
  Write(root + "/ours/old.txt", "old");
  {
    TemporaryFolder folder(root + "/ours", "test");
    Write(folder.GetPath() + "/new.txt", "new");
    ARTICULATE_CHECK(failures, Read(root + "/ours/old.txt") == "old", "the old folder stays while the new one is made");
  }
  ARTICULATE_CHECK(failures, Read(root + "/ours/old.txt") == "old", "an abandoned temporary folder changes nothing");
  {
    TemporaryFolder folder(root + "/ours", "test");
    Write(folder.GetPath() + "/new.txt", "new");
    folder.Commit();
  }
  ARTICULATE_CHECK(failures, Read(root + "/ours/new.txt") == "new" && Read(root + "/ours/old.txt").empty() &&
      IsOutputFolder(root + "/ours"), "committed: the new folder, marked, in place of the old");
  int leftovers = 0;
  {
    std::string listing;
    if (FILE* ls = ::popen(("ls -a '" + root + "'").c_str(), "r"))
    {
      char line[512];
      while (std::fgets(line, sizeof(line), ls))
      {
        listing += line;
      }
      ::pclose(ls);
    }
    leftovers = listing.find(".part-") != std::string::npos || listing.find(".old-") != std::string::npos;
  }
  ARTICULATE_CHECK(failures, !leftovers, "no temporary folder left");

  // PNG files: whole, truncated, a damaged chunk, not a PNG.
  vtkNew<vtkImageData> image;
  image->SetDimensions(16, 8, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  for (int k = 0; k < 16 * 8; ++k)
  {
    static_cast<unsigned char*>(image->GetScalarPointer())[k] = static_cast<unsigned char>(k * 7);
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->WriteToMemoryOn();
  writer->Write();
  const std::string png(reinterpret_cast<const char*>(writer->GetResult()->GetPointer(0)),
    static_cast<std::size_t>(writer->GetResult()->GetNumberOfTuples()));
  Write(root + "/good.png", png);
  Write(root + "/short.png", png.substr(0, png.size() - 15));
  std::string damaged = png;
  damaged[45] = static_cast<char>(damaged[45] ^ 0x55);
  Write(root + "/damaged.png", damaged);
  ARTICULATE_CHECK(failures, ErrorOf([&] { CheckPNGFile(root + "/good.png"); }).empty() && HasPNGSignature(root + "/good.png"), "a whole PNG");
  ARTICULATE_CHECK(failures, ErrorOf([&] { CheckPNGFile(root + "/short.png"); }).find("truncated") != std::string::npos, "a truncated PNG");
  ARTICULATE_CHECK(failures, ErrorOf([&] { CheckPNGFile(root + "/damaged.png"); }).find("fails its CRC") != std::string::npos, "a damaged chunk");
  ARTICULATE_CHECK(failures, ErrorOf([&] { CheckPNGFile(root + "/inputs/audio.wav"); }).find("not a PNG") != std::string::npos, "not a PNG");

  // Collections: written and read back; a repeated or non-numeric timestep is refused.
  WriteCollection(root + "/c.pvd", { { 0.05, "f/b.vti" }, { 0.025, "f/a.vti" } });
  const auto entries = ReadCollection(root + "/c.pvd");
  ARTICULATE_CHECK(failures, entries.size() == 2 && entries[0].File == "f/a.vti" && entries[0].Time == 0.025 &&
      entries[1].Time == 0.05, "collection round trip, ordered by time");
  Write(root + "/twice.pvd", "<VTKFile type=\"Collection\"><Collection><DataSet timestep=\"1\" file=\"a\"/>"
                             "<DataSet timestep=\"1\" file=\"b\"/></Collection></VTKFile>");
  Write(root + "/text.pvd", "<VTKFile type=\"Collection\"><Collection><DataSet timestep=\"one\" file=\"a\"/>"
                            "</Collection></VTKFile>");
  ARTICULATE_CHECK(failures, ErrorOf([&] { ReadCollection(root + "/twice.pvd"); }).find("listed twice (a and b)") != std::string::npos, "a repeated timestep");
  ARTICULATE_CHECK(failures, ErrorOf([&] { ReadCollection(root + "/text.pvd"); }).find("timestep 'one', not a number") != std::string::npos, "a timestep that is not a number");

  // What killed runs left: a dead process's marked temporary folder is
  // removed, its old version moved aside put back where the new one never
  // came (or removed where it did); files, unmarked folders and a live
  // process's temporaries stay.
  {
    const pid_t child = ::fork();
    if (child == 0)
    {
      ::_exit(0);
    }
    ::waitpid(child, nullptr, 0);
    const std::string dead = std::to_string(child), alive = std::to_string(::getpid());
    const std::string left = root + "/killed";
    MakeOutputFolder(left + "/.stage.part-" + dead + "-0", "TestOutputFolders");
    MakeDirectories(left + "/.stage.part-" + dead + "-0/frames");
    Write(left + "/.labels.tsv.part-" + dead + "-3", "half");
    MakeOutputFolder(left + "/.model.old-" + dead + "-1", "TestOutputFolders");
    Write(left + "/.model.old-" + dead + "-1/model.json", "the only model");
    MakeOutputFolder(left + "/.registered.old-" + dead + "-2", "TestOutputFolders");
    MakeDirectories(left + "/registered");
    MakeDirectories(left + "/.photos.part-" + dead + "-5"); // not ours: no mark
    MakeDirectories(left + "/.busy.part-" + alive + "-7");
    MakeDirectories(left + "/.mine.part-x");
    { TemporaryFolder next(left + "/stage", "TestOutputFolders"); }
    ARTICULATE_CHECK(failures, !articulate_test::FileExists(left + "/.stage.part-" + dead + "-0"),
      "a dead run's temporary folder removed");
    ARTICULATE_CHECK(failures, articulate_test::FileExists(left + "/.labels.tsv.part-" + dead + "-3") &&
        articulate_test::FileExists(left + "/.photos.part-" + dead + "-5"), "files and unmarked folders never removed");
    ARTICULATE_CHECK(failures, Read(left + "/model/model.json") == "the only model", "the only version put back");
    ARTICULATE_CHECK(failures, !articulate_test::FileExists(left + "/.registered.old-" + dead + "-2") &&
        articulate_test::FileExists(left + "/registered"), "an old version beside its replacement removed");
    ARTICULATE_CHECK(failures, articulate_test::FileExists(left + "/.busy.part-" + alive + "-7") &&
        articulate_test::FileExists(left + "/.mine.part-x"), "a live run's and a user's names kept");
  }

  // Messages name outputs, not the temporary names they are built under.
  ARTICULATE_CHECK(failures,
    OutputNamesIn(".s.part-1733-0/sequences/.short-01.part-1733-3/scans.pvd: write failed (disk full?)") ==
      "s/sequences/short-01/scans.pvd: write failed (disk full?)",
    OutputNamesIn(".s.part-1733-0/sequences/.short-01.part-1733-3/scans.pvd: write failed (disk full?)"));
  ARTICULATE_CHECK(failures, OutputNamesIn("/a/.model.part-12-0/model.json and 'b/.x.tsv.part-3-4'") ==
      "/a/model/model.json and 'b/x.tsv'", OutputNamesIn("/a/.model.part-12-0/model.json and 'b/.x.tsv.part-3-4'"));
  ARTICULATE_CHECK(failures, OutputNamesIn("a/.hidden/b.part.txt") == "a/.hidden/b.part.txt", "a user's hidden name kept");

  // Provenance: a collection and its frames recorded, written, read back;
  // unchanged inputs pass (also with new times, by their hash), changed or
  // missing ones are named.
  MakeDirectories(root + "/corpus/scans");
  MakeDirectories(root + "/corpus/out");
  Write(root + "/corpus/scans/a.vti", "frame a");
  Write(root + "/corpus/scans/b.vti", "frame b");
  WriteCollection(root + "/corpus/scans.pvd", { { 0.0, "scans/a.vti" }, { 0.025, "scans/b.vti" } });
  Provenance made;
  made.Stage = "preprocess";
  made.Inputs = RecordCollection(root + "/corpus", "scans.pvd");
  made.Settings = { { "roi", { 0, 1, 2, 3 } } };
  WriteProvenance(root + "/corpus/out", made);
  Provenance back;
  const bool read = ReadProvenance(root + "/corpus/out", back);
  ARTICULATE_CHECK(failures, read && back.Stage == "preprocess" && back.Inputs.size() == 3 &&
      back.Inputs[2].File == "scans/b.vti" && back.Inputs[2].Size == 7 && back.Inputs[2].Hash == made.Inputs[2].Hash &&
      back.Inputs[2].Modified == made.Inputs[2].Modified && back.Settings == made.Settings,
    "provenance round trip");
  Provenance none;
  ARTICULATE_CHECK(failures, !ReadProvenance(root + "/corpus/scans", none), "no record: an output of an earlier version");
  auto unchanged = [&] { return ErrorOf([&] { CheckInputsUnchanged(root + "/corpus", back, "out"); }); };
  ARTICULATE_CHECK(failures, unchanged().empty(), unchanged());
  Write(root + "/corpus/scans/b.vti", "frame b"); // the same bytes, a new time
  ::utime((root + "/corpus/scans/b.vti").c_str(), nullptr);
  ARTICULATE_CHECK(failures, unchanged().empty(), "the same bytes at a new time: " << unchanged());
  Write(root + "/corpus/scans/b.vti", "frame c"); // the same size, other bytes
  ARTICULATE_CHECK(failures,
    unchanged().find("out: made by articulate preprocess from scans/b.vti, which has changed since (7 bytes then, 7 now): "
                     "run articulate preprocess " + root + "/corpus again") == 0,
    unchanged());
  std::remove((root + "/corpus/scans/b.vti").c_str());
  ARTICULATE_CHECK(failures, unchanged().find("from scans/b.vti, which is gone") != std::string::npos, unchanged());
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
