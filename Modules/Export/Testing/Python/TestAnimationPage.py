"""The browser page against what a browser does with it: written from the
.glb of the C++ test (a model of 4 components and its trajectory) and a WAV,
it holds everything (no reference outside the file), headless Chromium opens
it with no console message, three's own GLTFLoader reads the .glb (the page
says "ready: 4 morph targets" and the duration), and its screenshot shows
the face (bright pixels in the middle of a dark page, none in a page without
a face); a missing .glb or three.js is refused with nothing written. Skips
when Chromium is not installed."""
import os
import re
import shutil
import struct
import subprocess
import sys
import wave

import articulate
from vtkmodules.vtkIOImage import vtkPNGReader

work = os.path.join(os.environ.get("ARTICULATE_TEST_OUTPUT_DIR", "."), "page")
os.makedirs(work, exist_ok=True)
glb = os.path.join(os.environ.get("ARTICULATE_GLTF_DIR", "."), "TestGLTFAnimation.glb")
chromium = shutil.which("chromium") or shutil.which("chromium-browser")
if not chromium:
    print("chromium is not installed: the page is not opened (Debian package chromium)")
    sys.exit(125)
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAILED:", what)


def browse(page, *args):
    """Runs headless Chromium on the page (software WebGL) and returns its stdout and console lines."""
    done = subprocess.run([chromium, "--headless", "--no-sandbox", "--enable-unsafe-swiftshader", "--use-angle=swiftshader",
                           "--virtual-time-budget=10000", "--window-size=640,480", "--enable-logging=stderr", "--v=0",
                           *args, page], capture_output=True, text=True, timeout=120)
    return done.stdout, [l for l in done.stderr.splitlines() if ":CONSOLE" in l]


def bright_share(png, box):
    """The share of pixels in box (x0, y0, x1, y1, from the top left) brighter than the page's background."""
    reader = vtkPNGReader()
    reader.SetFileName(png)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    bright = total = 0
    for y in range(box[1], box[3]):
        for x in range(box[0], box[2]):
            index = (height - 1 - y) * width + x  # VTK's rows start at the bottom
            if sum(scalars.GetComponent(index, c) for c in range(3)) / 3 > 80:
                bright += 1
            total += 1
    return bright / total


audio = os.path.join(work, "tone.wav")
with wave.open(audio, "wb") as w:
    w.setnchannels(1)
    w.setsampwidth(2)
    w.setframerate(16000)
    w.writeframes(b"".join(struct.pack("<h", int(8000 * (i // 8 % 2 * 2 - 1))) for i in range(16000)))

page = os.path.join(work, "page.html")
writer = articulate.vtkAnimationPageWriter()
writer.SetFileName(page)
writer.SetGLBFile(glb)
writer.SetAudioFile(audio)
writer.SetTitle("Test <page>")
check(writer.Write(), "write: %s" % writer.GetErrorMessage())
text = open(page).read()
references = re.findall(r'(?:src|href)\s*=\s*"([^"]*)"', text) + re.findall(r"\bimport\s[^;]*?from\s*'([^']*)'", text)
outside = [r for r in references if not (r.startswith("data:") or r.startswith("three"))]
check(not outside and "http://" not in text.split("<script type=\"module\">")[-1] and "<title>Test &lt;page&gt;</title>" in text,
      "self-contained: %r" % outside[:5])

dom, console = browse(page, "--dump-dom")
status = re.search(r'<span id="status">([^<]*)</span>', dom)
check(status and status.group(1) == "ready: 4 morph targets, 1.66 s", "the page's status: %r" % (status.group(1) if status else dom[-300:]))
check(not console, "no console messages: %r" % console[:3])
shot = os.path.join(work, "page.png")
browse(page, "--screenshot=" + shot)
face = bright_share(shot, (220, 140, 420, 300)) if os.path.exists(shot) else 0
check(face > 0.5, "the face fills the middle of the screenshot: %.2f bright" % face)

# Without a face (a .glb whose mesh is far away), the middle is dark: the check above can fail.
empty = os.path.join(work, "empty.html")
text = open(page).read().replace("camera.position.set(centre.x, centre.y, centre.z + distance);",
                                 "camera.position.set(centre.x, centre.y, centre.z - 100 * distance);")
open(empty, "w").write(text)
browse(empty, "--screenshot=" + os.path.join(work, "empty.png"))
check(bright_share(os.path.join(work, "empty.png"), (220, 140, 420, 300)) < 0.05, "a page without the face is dark")

for glb_file, three, expected in ((os.path.join(work, "none.glb"), "", "none.glb"), (audio, "", "not a binary glTF"),
                                  (glb, work, "three.js has no")):
    bad = articulate.vtkAnimationPageWriter()
    bad.GlobalWarningDisplayOff()
    bad.SetFileName(os.path.join(work, "bad.html"))
    bad.SetGLBFile(glb_file)
    bad.SetThreeDirectory(three)
    check(not bad.Write() and expected in bad.GetErrorMessage(), "refused: %r" % bad.GetErrorMessage())
check(not os.path.exists(os.path.join(work, "bad.html")), "nothing written")

if failures:
    sys.exit(1)
