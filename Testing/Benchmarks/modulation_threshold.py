"""The automatic modulation threshold (vtkPhaseShiftReader AutomaticModulation)
against the fixed one (3 grey levels), on what has a reference:

- a simulated still stack (the virtual scanner's camera images, with its
  noise): decoded pixels the projector does not light (background, shadow:
  the truth's TrueRegion and Shadow) and lit pixels lost;
- the real kamino410 capture: agreement with its author's own decoding.

Usage: /usr/bin/python3 modulation_threshold.py BUILD WORK [SHARED_DATA]
(BUILD's Python modules on the path; WORK gets a simulated corpus)."""
import os
import subprocess
import sys

build, work = sys.argv[1], sys.argv[2]
shared = sys.argv[3] if len(sys.argv) > 3 else os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "data")
sys.path.insert(0, os.path.join(build, "lib", "python3", "dist-packages"))
import articulate  # noqa: E402
import vtkmodules.vtkIOImage as io_image  # noqa: E402
import vtkmodules.vtkIOXML as io_xml  # noqa: E402

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")


def decode(spec, folder, automatic, time=0.0):
    reader = articulate.vtkPhaseShiftReader()
    reader.SetDescriptionFileName(spec)
    if folder:
        reader.SetDirectory(folder)
    reader.SetAutomaticModulation(automatic)
    reader.UpdateTimeStep(time)
    return reader


def noisy_copy(spec, folder, sigma, seed=1):
    """The stack of `spec` with Gaussian noise of sigma grey levels added to
    every image (a camera with more ambient light and gain), as 8-bit PNGs."""
    import json
    import numpy
    from vtkmodules.util import numpy_support
    description = json.load(open(spec))
    os.makedirs(folder, exist_ok=True)
    random = numpy.random.default_rng(seed)
    for image in description["images"]:
        reader = io_image.vtkPNGReader()
        reader.SetFileName(os.path.join(os.path.dirname(spec), image["file"]))
        reader.Update()
        data = reader.GetOutput()
        pixels = numpy_support.vtk_to_numpy(data.GetPointData().GetScalars()).astype(float)
        noisy = numpy.clip(numpy.round(pixels + random.normal(0.0, sigma, pixels.shape)), 0, 255).astype(numpy.uint8)
        data.GetPointData().SetScalars(numpy_support.numpy_to_vtk(noisy, deep=1))
        writer = io_image.vtkPNGWriter()
        writer.SetInputData(data)
        writer.SetFileName(os.path.join(folder, image["file"]))
        writer.Write()
    json.dump(description, open(os.path.join(folder, "patterns.json"), "w"))
    return os.path.join(folder, "patterns.json")


def simulated(size, sigma=0.0):
    corpus = os.path.join(work, "threshold-" + size)
    if not os.path.exists(os.path.join(corpus, "corpus.json")):
        subprocess.run([os.path.join(build, "bin", "articulate"), "simulate", "-o", corpus, "--count", "1", "--size", size,
                        "--level", "patterns"], check=True, capture_output=True)
    sequence = sorted(os.listdir(os.path.join(corpus, "sequences")))[0]
    truth = io_xml.vtkXMLImageDataReader()
    truth.SetFileName(os.path.join(corpus, "truth", sequence, "scans", "frame_00000.vti"))
    truth.Update()
    region = truth.GetOutput().GetPointData().GetArray("TrueRegion")
    shadow = truth.GetOutput().GetPointData().GetArray("Shadow")
    lit = [region.GetValue(k) != 255 and not shadow.GetValue(k) for k in range(region.GetNumberOfTuples())]
    spec = os.path.join(corpus, "sequences", sequence, "patterns", "patterns.json")
    if sigma > 0:
        # Frame 0's still stack only: the seven images before the first cycle.
        import json
        still = json.load(open(spec))
        still["images"] = [image for image in still["images"] if image.get("frame", 0) == 0]
        json.dump(still, open(os.path.join(work, "still.json"), "w"))
        os.replace(os.path.join(work, "still.json"), os.path.join(os.path.dirname(spec), "still.json"))
        spec = noisy_copy(os.path.join(os.path.dirname(spec), "still.json"), os.path.join(work, "noisy-%g" % sigma), sigma)
    for automatic in (False, True):
        reader = decode(spec, "", automatic)
        valid = reader.GetOutput().GetPointData().GetArray("Valid")
        decoded = sum(valid.GetValue(k) != 0 for k in range(len(lit)))
        unlit = sum(valid.GetValue(k) != 0 and not lit[k] for k in range(len(lit)))
        lost = sum(lit[k] and valid.GetValue(k) == 0 for k in range(len(lit)))
        print("simulated %s%s, %s: threshold %.2f grey levels; %d pixels decoded, %d of them unlit (%.2f %%); %d of %d lit "
              "pixels not decoded (%.2f %%)" % (size, " + noise %g" % sigma if sigma else "", "automatic" if automatic else "fixed", reader.GetUsedMinimumModulation(),
                                                decoded, unlit, 100.0 * unlit / max(1, decoded), lost, sum(lit),
                                                100.0 * lost / max(1, sum(lit))))


def kamino():
    folder = os.path.join(shared, "structured-light", "kamino410-object2")
    if not os.path.exists(os.path.join(folder, "pat00.png")):
        print("kamino410: the shared capture is not at " + folder)
        return
    author = io_image.vtkPNGReader()
    author.SetFileName(os.path.join(folder, "vizualized.png"))
    author.Update()
    truth = author.GetOutput().GetPointData().GetScalars()
    for automatic in (False, True):
        reader = decode(os.path.join(root, "Data", "patterns", "kamino410-object2.json"), folder, automatic)
        out = reader.GetOutput().GetPointData()
        for axis, name, channel in ((0, "x", 2), (1, "y", 1)):
            ours, ok = out.GetArray("Projector" + name.upper()), out.GetArray("Valid" + name.upper())
            both = agree = ours_only = author_only = 0
            for k in range(ours.GetNumberOfTuples()):
                theirs = truth.GetComponent(k, 0) == 128
                if not ok.GetValue(k):
                    author_only += theirs
                    continue
                if not theirs:
                    ours_only += 1
                    continue
                both += 1
                a, b = int(ours.GetValue(k)) % 256, int(truth.GetComponent(k, channel))
                agree += min(abs(a - b), 256 - abs(a - b)) <= 1
            print("kamino410 %s, %s: threshold %.2f; %d decoded by both, %.2f %% within 1 px; %d by us only, %d by the "
                  "author only" % (name, "automatic" if automatic else "fixed", reader.GetUsedMinimumModulation(), both,
                                   100.0 * agree / max(1, both), ours_only, author_only))


simulated("320x240")
for sigma in (2.0, 4.0, 8.0):
    simulated("320x240", sigma)
kamino()
