"""Bad input that once destroyed data or crashed (issue 22), each a check:
outputs that are inputs or hold them are refused, folders the toolkit did not
write are never replaced without --force, a failed run leaves the old result
as it was, and damaged files give one line instead of a crash."""
import hashlib
import math
import os
import resource
import shutil
import signal
import struct
import subprocess
import sys

from articulate_cli_test import CommandLineTest

test = CommandLineTest(sys.argv[1], sys.argv[2])
work, run, check = test.work, test.run, test.check


def path(*parts):
    return os.path.join(work, *parts)


def digest(folder):
    """Names and contents of every file under folder (or of one file)."""
    if os.path.isfile(folder):
        return hashlib.sha1(open(folder, "rb").read()).hexdigest()
    entries = []
    for root, _, files in os.walk(folder):
        for f in sorted(files):
            p = os.path.join(root, f)
            entries.append((os.path.relpath(p, folder), hashlib.sha1(open(p, "rb").read()).hexdigest()))
    return sorted(entries)


def refused(rc, err):
    """Exit 1 with one error line, the last (progress lines may come before
    it; a crash gives a negative status and no such line)."""
    lines = err.splitlines()
    return rc == 1 and lines and lines[-1].startswith("articulate: error:") and \
        sum(l.startswith("articulate: error:") for l in lines) == 1


def leftovers(folder):
    return [f for f in os.listdir(folder) if ".part-" in f or ".old-" in f]


# ---------------------------------------------------------------- scan-level corpus
rc, out, err = run("simulate", "-o", "s1", "--count", "1", "--size", "160x120")
check(rc == 0, "simulate: %r" % err)
sequence = path("s1", "sequences", "short-01")
scans = os.path.join(sequence, "scans")
before = digest(scans)
check(len(before) > 50, "the simulated sequence has its frames: %d files" % len(before))

# pcd onto its own input folder, and onto the current folder.
rc, out, err = run("pcd", "s1/sequences/short-01/scans.pvd", "-o", "s1/sequences/short-01/scans")
check(refused(rc, err) and "holding the input" in err and digest(scans) == before, "pcd onto its input: %r" % err)
listing = sorted(os.listdir(work))
rc, out, err = run("pcd", "s1/sequences/short-01/scans.pvd", "-o", ".")
check(refused(rc, err) and sorted(os.listdir(work)) == listing and digest(scans) == before, "pcd -o .: %r" % err)

# A user's folder is not replaced without --force; a folder pcd wrote is.
os.makedirs(path("mine"))
with open(path("mine", "notes.txt"), "w") as f:
    f.write("my notes\n")
rc, out, err = run("pcd", "s1/sequences/short-01/scans.pvd", "-o", "mine")
check(refused(rc, err) and "not written by articulate" in err and digest(path("mine")) == [
    ("notes.txt", hashlib.sha1(b"my notes\n").hexdigest())], "pcd onto a user's folder: %r" % err)
rc, out, err = run("pcd", "s1/sequences/short-01/scans.pvd", "-o", "clouds")
frames = len(before) - 1  # less the output mark
check(rc == 0 and len([f for f in os.listdir(path("clouds")) if f.endswith(".pcd")]) == frames, "pcd: %r" % err)
rc, out, err = run("pcd", "s1/sequences/short-01/scans.pvd", "-o", "clouds")
check(rc == 0 and not leftovers(work), "pcd again onto its own output: %r" % err)
rc, out, err = run("pcd", "s1/sequences/short-01/scans.pvd", "-o", "mine", "--force")
check(rc == 0 and not os.path.exists(path("mine", "notes.txt")), "pcd --force: %r" % err)

# flow onto one of its inputs.
frame0 = os.path.join(scans, "frame_00000.vti")
kept = digest(frame0)
rc, out, err = run("flow", frame0, os.path.join(scans, "frame_00001.vti"), "--channels", "Texture", "-o", frame0)
check(refused(rc, err) and "is the input" in err and digest(frame0) == kept, "flow -o its input: %r" % err)

# A mouth region reaching the frame's edge (heap corruption once).
rc, out, err = run("preprocess", "s1", "--roi", "0,160,0,120")
check(rc in (0, 1) and (rc == 0 or refused(rc, err)), "preprocess --roi at the edge: %d %r" % (rc, err[-300:]))

# Broken frames after the first: an error naming the frame, never a copy of
# the frame before, and no preprocessed sequence.
def broken_corpus(name, damage):
    shutil.rmtree(path(name), ignore_errors=True)
    shutil.copytree(path("s1"), path(name), ignore=shutil.ignore_patterns("preprocessed"))
    damage(os.path.join(path(name), "sequences", "short-01"))
    return run("preprocess", name)


def truncate(folder):
    frame = os.path.join(folder, "scans", "frame_00005.vti")
    with open(frame, "r+b") as f:
        f.truncate(os.path.getsize(frame) // 2)


def nan_coordinates(folder):
    import vtkmodules.vtkIOXML as ioxml
    frame = os.path.join(folder, "scans", "frame_00007.vti")
    reader = ioxml.vtkXMLImageDataReader()
    reader.SetFileName(frame)
    reader.Update()
    image = reader.GetOutput()
    valid = image.GetPointData().GetArray("Valid")
    coords = image.GetPointData().GetArray("Coordinates")
    k = next(k for k in range(valid.GetNumberOfTuples()) if valid.GetTuple1(k))
    coords.SetTuple3(k, float("nan"), 0.0, 0.0)
    writer = ioxml.vtkXMLImageDataWriter()
    writer.SetInputData(image)
    writer.SetFileName(frame)
    writer.Write()


def twice(folder):
    pvd = os.path.join(folder, "scans.pvd")
    text = open(pvd).read().replace('timestep="0.1"', 'timestep="0.075"')
    open(pvd, "w").write(text)


for name, damage, message in [("b-truncated", truncate, "frame_00005.vti: the frame is damaged or empty"),
                              ("b-nan", nan_coordinates, "frame_00007.vti: 1 pixels marked valid have NaN"),
                              ("b-twice", twice, "timestep 0.075 is listed twice")]:
    rc, out, err = broken_corpus(name, damage)
    check(refused(rc, err) and message in err and not os.path.exists(path(name, "preprocessed", "short-01", "scans.pvd")),
          "preprocess with %s: %r" % (name, err.splitlines()[-1:] if err else err))

# ---------------------------------------------------------------- camera images
rc, out, err = run("simulate", "-o", "p1", "--count", "1", "--size", "160x120", "--level", "patterns")
check(rc == 0, "simulate patterns: %r" % err)
patterns = path("p1", "sequences", "short-01", "patterns")
images = digest(patterns)
rc, out, err = run("decode", patterns, "--spec", os.path.join(patterns, "patterns.json"), "-o", patterns + ".pvd")
check(refused(rc, err) and "holding the input" in err and digest(patterns) == images, "decode onto the images: %r" % err)
os.makedirs(path("u"))
with open(path("u", "keep.txt"), "w") as f:
    f.write("mine\n")
rc, out, err = run("decode", patterns, "--spec", os.path.join(patterns, "patterns.json"), "-o", "u.pvd")
check(refused(rc, err) and "not written by articulate" in err and os.path.exists(path("u", "keep.txt"))
      and not os.path.exists(path("u.pvd")) and not leftovers(work), "decode onto a user's folder: %r" % err)

# A preview that cannot be written is refused before decoding (the output
# was written and then the command failed).
spec = os.path.join(patterns, "patterns.json")
for preview, message in (("nofolder/p.png", "nofolder does not exist"), ("p.jpg", "must end in .png")):
    rc, out, err = run("decode", patterns, "--spec", spec, "-o", "pre.vti", "--frame", "2", "--preview", preview)
    check(refused(rc, err) and message in err and not os.path.exists(path("pre.vti")),
          "decode --preview %s: %r" % (preview, err))

# A truncated camera image (a segfault in vtkPNGReader once): one line naming it.
damaged = path("damaged")
shutil.copytree(patterns, damaged)
image = os.path.join(damaged, "image_00012.png")
with open(image, "r+b") as f:
    f.truncate(os.path.getsize(image) // 2)
rc, out, err = run("decode", damaged, "--spec", os.path.join(damaged, "patterns.json"), "-o", "damaged.vti",
                   "--frame", "2")
check(refused(rc, err) and "image_00012.png: the PNG image is truncated" in err, "decode a truncated PNG: %r" % err)
rc, out, err = run("flow", image, os.path.join(damaged, "image_00013.png"), "-o", "damaged.flo")
check(refused(rc, err) and "image_00012.png: the PNG image is truncated" in err, "flow of a truncated PNG: %r" % err)
with open(image, "wb") as f:
    f.write(open(os.path.join(patterns, "image_00012.png"), "rb").read()[:-20] + b"\0" * 20)
rc, out, err = run("flow", image, os.path.join(damaged, "image_00013.png"), "-o", "damaged.flo")
check(refused(rc, err) and "damaged PNG image" in err, "flow of a damaged PNG: %r" % err)

# ---------------------------------------------------------------- raw frames
os.makedirs(path("raw"))
w, h = 6, 4


def raw_frame(name, f, size=w * h, valid=False, nan_at=None):
    texture = bytes((10 * f + k) % 256 for k in range(size))
    mask = bytes(0 if valid else 1 for _ in range(size))
    xyz = [c * 100.0 + f + k for c in range(3) for k in range(size)]
    if nan_at is not None:
        xyz[2 * size + nan_at] = float("nan")
    xyz = struct.pack("<%df" % len(xyz), *xyz)
    with open(path(name), "wb") as out_file:
        out_file.write(texture + mask + xyz)


for f in range(3):
    raw_frame("raw/scan_%02d.bin" % f, f)
raw_before = digest(path("raw"))
rc, out, err = run("import-raw", "raw/scan_%02d.bin", "--size", "6x4", "-o", "raw.pvd")
check(refused(rc, err) and "holding the input" in err and digest(path("raw")) == raw_before,
      "import-raw onto its input folder: %r" % err)
rc, out, err = run("import-raw", "raw/scan_%s.bin", "--size", "6x4", "-o", "s.pvd")
check(refused(rc, err) and "one printf number" in err, "import-raw with %%s: %r" % err)
rc, out, err = run("import-raw", "raw/scan_%02d%n.bin", "--size", "6x4", "-o", "s.pvd")
check(refused(rc, err) and "one printf number" in err, "import-raw with two conversions: %r" % err)
rc, out, err = run("import-raw", "raw/scan_%02d.bin", "--size", "6x4", "-o", "tw.pvd")
check(rc == 0, "import-raw: %r" % err)
good = (digest(path("tw.pvd")), digest(path("tw")))
for f in range(3):
    raw_frame("bad_%02d.bin" % f, f, w * h if f < 2 else w * h - 3)
rc, out, err = run("import-raw", "bad_%02d.bin", "--size", "6x4", "-o", "tw.pvd")
check(refused(rc, err) and (digest(path("tw.pvd")), digest(path("tw"))) == good and not leftovers(work),
      "a failed import-raw keeps the good sequence: %r" % err)

# NaN coordinates of a pixel the mask calls valid (imported as valid once):
# refused, naming the frame; a sequence with a gap (it ended there silently).
os.makedirs(path("rawnan"))
for f in range(3):
    raw_frame("rawnan/scan_%02d.bin" % f, f, valid=True, nan_at=7 if f == 1 else None)
rc, out, err = run("import-raw", "rawnan/scan_%02d.bin", "--size", "6x4", "-o", "nan.pvd")
check(refused(rc, err) and "scan_01.bin" in err and "not a finite number" in err and not os.path.exists(path("nan.pvd")),
      "import-raw of a NaN coordinate marked valid: %r" % err)
os.makedirs(path("rawgap"))
for f in (0, 1, 3, 4):
    raw_frame("rawgap/scan_%02d.bin" % f, f, valid=True)
rc, out, err = run("import-raw", "rawgap/scan_%02d.bin", "--size", "6x4", "-o", "gap.pvd")
check(refused(rc, err) and "scan_02.bin" in err and "gap" in err and "frame 3" in err and
      not os.path.exists(path("gap.pvd")), "import-raw of a sequence with a gap: %r" % err)

# ---------------------------------------------------------------- speech
rc, out, err = run("speak", "Bobby ripped the ledger.", "-o", "said")
check(rc == 0, "speak: %r" % err)
audio = path("said", "audio.wav")
recording = digest(audio)
for args in (["-o", audio], ["-o", "said/out.tsv", "--words", audio], ["-o", "said/transcript.txt"]):
    rc, out, err = run("align", audio, "--text", "Bobby ripped the ledger.", *args)
    check(refused(rc, err) and digest(audio) == recording, "align %s: %r" % (args, err))
check(open(path("said", "transcript.txt")).read() == "Bobby ripped the ledger.\n", "the transcript is untouched")

# Options that must be finite numbers in range, and empty texts: one line each.
for args, message in [
        (["preprocess", "s1", "--depth-jump", "-1"], "--depth-jump: '-1' is not a finite number > 0"),
        (["preprocess", "s1", "--depth-jump", "nan"], "--depth-jump: 'nan' is not a finite number > 0"),
        (["preprocess", "s1", "--cavity-depth", "inf"], "--cavity-depth: 'inf' is not a finite number >= 0"),
        (["preprocess", "s1", "--max-fringe-residual", "nan"], "--max-fringe-residual: 'nan' is not a finite number >= 0"),
        (["preprocess", "s1", "--min-relative-modulation", "2"], "--min-relative-modulation: Value 2 not in range"),
        (["preprocess", "s1", "--max-hole", "-5"], "--max-hole"),
        (["preprocess", "s1", "--hole-fill", "telea"], "--hole-fill 'telea' is not biharmonic or derivative-smoothing"),
        (["flow", "a.pgm", "b.pgm", "-o", "x.flo", "--contrast", "nan"], "--contrast: 'nan' is not a finite number >= 0"),
        (["flow", "a.pgm", "b.pgm", "-o", "x.flo", "--relaxation", "-1"], "--relaxation"),
        (["flow", "a.pgm", "b.pgm", "-o", "x.flo", "--window", "100001"], "--window"),
        (["label", "s1", "--lead", "-1"], "--lead: '-1' is not a finite number >= 0"),
        (["label", "s1", "--lead", "nan"], "--lead: 'nan' is not a finite number >= 0"),
        (["simulate", "-o", "zero", "--count", "0"], "--count"),
        (["speak", "  ", "-o", "nothing"], "nothing to say: the text is empty"),
        (["align", audio, "--text", "", "-o", "said/empty.tsv"], "--text: the transcript is empty")]:
    rc, out, err = run(*args)
    check(rc in (1, 2) and err.count("\n") == 1 and message in err and len(err) < 200, "%s: %r" % (" ".join(args), err))
# A recording cut in half (a full disk, a killed recorder): aligned as far as
# it goes, with a warning; NaN in a float WAV: refused (it said "no speech").
data = open(audio, "rb").read()
with open(path("said", "half.wav"), "wb") as f:
    f.write(data[:len(data) // 2])
rc, out, err = run("align", path("said", "half.wav"), "--text", "Bobby ripped", "-o", "said/half.tsv")
check(rc == 0 and "half.wav: the header announces" in err and "cut short" in err and os.path.exists(path("said", "half.tsv")),
      "align of a cut WAV: %r" % err)
samples = [0.1 * math.sin(k / 7.0) for k in range(16000)]
samples[8000] = float("nan")
payload = struct.pack("<%df" % len(samples), *samples)
with open(path("said", "nan.wav"), "wb") as f:
    f.write(b"RIFF" + struct.pack("<I", 36 + len(payload)) + b"WAVEfmt " +
            struct.pack("<IHHIIHH", 16, 3, 1, 16000, 64000, 4, 32) + b"data" + struct.pack("<I", len(payload)) + payload)
rc, out, err = run("align", path("said", "nan.wav"), "--text", "Bobby", "-o", "said/nan.tsv")
check(refused(rc, err) and "nan.wav: sample 8000 (at 0.5" in err and "not a finite number" in err and
      not os.path.exists(path("said", "nan.tsv")), "align of NaN audio: %r" % err)

# A reference that cannot be read: refused before the alignment is written.
rc, out, err = run("align", audio, "--text", "Bobby ripped the ledger.", "-o", "said/ref.tsv",
                   "--reference", "said/missing.TextGrid")
check(refused(rc, err) and "missing.TextGrid" in err and not os.path.exists(path("said", "ref.tsv")),
      "align with a missing reference: %r" % err)
open(path("empty.txt"), "w").close()
rc, out, err = run("align", audio, "--transcript", "empty.txt", "-o", "said/empty.tsv")
check(refused(rc, err) and "empty.txt: the transcript is empty" in err and not os.path.exists(path("said", "empty.tsv")),
      "align with an empty transcript file: %r" % err)

# Another aligner's segments that do not belong to the recording (500 s), or none.
with open(path("s1", "sequences", "short-01", "wide.tsv"), "w") as f:
    f.write("start\tend\tphoneme\n0\t500\tAA\n500\t1000\tB\n")
with open(path("s1", "sequences", "short-01", "none.tsv"), "w") as f:
    f.write("start\tend\tphoneme\n")
for name, message in (("wide.tsv", "segment 1 (AA, 0-500 s) lies outside the recording"), ("none.tsv", "holds no segment")):
    rc, out, err = run("label", "s1", "--segments", name)
    check(refused(rc, err) and message in err and not os.path.exists(path("s1", "sequences", "short-01", "labels.tsv")),
          "label --segments %s: %r" % (name, err))

# ---------------------------------------------------------------- a full disk
# Files may grow to 16 kB only (RLIMIT_FSIZE: each write past it fails as on a
# full disk). A new corpus appears whole or not at all: no folder, no
# temporary one, and the message names the output, not its temporary name.
def limited():
    resource.setrlimit(resource.RLIMIT_FSIZE, (16384, 16384))
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)


p = subprocess.run([sys.argv[1], "simulate", "-o", "full", "--count", "1", "--size", "160x120"], cwd=work,
                   capture_output=True, text=True, preexec_fn=limited)
check(refused(p.returncode, p.stderr) and "write failed" in p.stderr and ".part-" not in p.stderr and
      "full/sequences/short-01/" in p.stderr and not os.path.exists(path("full")) and not leftovers(work),
      "simulate onto a full disk: %r" % p.stderr)

# ---------------------------------------------------------------- manifests
os.makedirs(path("deep"))
with open(path("deep", "corpus.json"), "w") as f:
    f.write("[" * 150000 + "]" * 150000)
rc, out, err = run("info", "deep")
check(refused(rc, err) and "nested deeper than" in err, "a corpus.json nested 150,000 deep: %d %r" % (rc, err[:200]))

test.finish("reliability checks passed")
