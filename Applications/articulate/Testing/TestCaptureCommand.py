"""articulate capture against Aravis's fake cameras: a recording from the
in-process fake camera has every frame on disk with the fake camera's known
pixels ((x + y + frame id) mod 255), increasing ids and timestamps in
capture.json, and is a corpus sequence that articulate decode reads; the
GigE Vision fake camera (arv-fake-gv-camera-0.8 on loopback, stopped by its
process id) killed in the middle of a recording makes capture exit non-zero
with the lost camera named, every frame recorded before it complete on disk
and capture.json saying where it stopped; bad options are one line of error.
Usage: TestCaptureCommand.py ARTICULATE WORK_DIR"""
import json
import os
import shutil
import signal
import subprocess
import sys
import time

import vtk

articulate, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("check failed: " + message)


def run(*args, timeout=120):
    p = subprocess.run([articulate, *args], cwd=work, capture_output=True, text=True, timeout=timeout)
    return p.returncode, p.stdout, p.stderr


def png(path):
    reader = vtk.vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


# In process: 22 frames, 160x120, 10 ms exposure (unit scale of the ramp).
rc, out, err = run("capture", "--camera", "Fake_1", "-o", "fake", "--frames", "22", "--size", "160x120",
                   "--exposure", "10000", "--rate", "200")
session = json.load(open(os.path.join(work, "fake", "sequences", "capture", "capture.json"))) if rc == 0 else {}
frames = session.get("frames", [])
check(rc == 0 and "[capture] 22 frames" in out and session.get("status") == "complete" and len(frames) == 22,
      "capture from Fake_1: %r %r" % (out, err))
ids = [f["frame_id"] for f in frames]
times = [f["timestamp_ns"] for f in frames]
check(all(b > a for a, b in zip(ids, ids[1:])) and all(b > a for a, b in zip(times, times[1:])),
      "ids and timestamps increase: %s" % ids[:5])
wrong = 0
for f in frames[::7]:
    image = png(os.path.join(work, "fake", "sequences", "capture", f["file"]))
    scalars = image.GetPointData().GetScalars()
    width, height = image.GetDimensions()[:2]
    for j in range(0, height, 13):
        for i in range(0, width, 11):
            y = height - 1 - j  # VTK row j is the image's row height - 1 - j
            wrong += int(scalars.GetTuple1(j * width + i)) != (i + y + f["frame_id"] % 65536) % 255
check(len(frames) == 22 and wrong == 0, "%d pixels are not the fake camera's ramp" % wrong)
check(json.load(open(os.path.join(work, "fake", "corpus.json")))["sequences"][0]["id"] == "capture", "corpus.json")
check(os.path.exists(os.path.join(work, "fake", "sequences", "capture", "patterns", "patterns.json")), "patterns.json")
rc, out, err = run("decode", "fake")
check("no calibration.json" in out and ("dropped frame" in out or "decoded" in out), "decode reads the capture: %r %r" % (out, err))

# A recording cannot be redone: capturing into an existing sequence is refused
# without --force (nothing touched), and with it the old one is replaced only
# by a complete new one.
session_file = os.path.join(work, "fake", "sequences", "capture", "capture.json")
recorded = open(session_file, "rb").read() if os.path.exists(session_file) else b""
rc, out, err = run("capture", "--camera", "Fake_1", "-o", "fake", "--frames", "5", "--size", "160x120")
check(rc == 1 and err.count("\n") == 1 and "the sequence exists" in err and open(session_file, "rb").read() == recorded,
      "capture into an existing sequence: %r" % err)
rc, out, err = run("capture", "--camera", "Fake_1", "-o", "fake", "--frames", "5", "--size", "160x120", "--force")
replaced = json.load(open(session_file)) if rc == 0 else {}
check(rc == 0 and replaced.get("frames_recorded") == 5 and
      not [f for f in os.listdir(os.path.join(work, "fake", "sequences")) if f.startswith(".")],
      "capture --force: %r %r" % (out, err))
# A region larger than the camera's sensor (a segfault once).
rc, out, err = run("capture", "--camera", "Fake_1", "-o", "huge", "--frames", "3", "--size", "100000x100000")
check(rc == 1 and err.count("\n") == 1 and "does not fit the camera" in err, "capture --size 100000x100000: %r" % err)
# A frame rate of 0 (accepted once, then a division by it).
rc, out, err = run("capture", "--camera", "Fake_1", "-o", "still", "--frames", "3", "--rate", "0")
check(rc in (1, 2) and err.count("\n") == 1 and "--rate" in err and not os.path.exists(os.path.join(work, "still")),
      "capture --rate 0: %r" % err)

# The live view (a render window; the tests run under Xvfb).
rc, out, err = run("capture", "--camera", "Fake_1", "-o", "viewed", "--frames", "40", "--size", "160x120", "--view")
check(rc == 0 and "[capture] 40 frames" in out and "5 shown" in out and "0 dropped" in out, "capture --view: %r %r" % (out, err))

rc, out, err = run("capture", "--camera", "Fake_1", "-o", "decoded", "--frames", "27", "--size", "160x120", "--view",
                   "--live-decode")
# 27 images of the thesis schedule: 7 absolute ones, then 4 tracking cycles of
# 5, so 5 3D frames, each decoded; every other one shown (0, 2, 4).
check(rc == 0 and "[capture] 27 frames" in out and "5 decoded live, 3 shown" in out, "capture --live-decode: %r %r" % (out, err))

# Bad options.
for args, message in [(["--camera", "10.9.9.9", "--frames", "3"], "10.9.9.9: cannot open the camera"),
                      (["--pixel-format", "RGB8", "--frames", "3"], "pixel format 'RGB8' is not supported"),
                      (["--frames", "0"], "--frames must be at least 1"),
                      (["--frames", "3", "--schedule", "random"], "--schedule 'random' is not thesis or none"),
                      (["--frames", "3", "--live-decode"], "--live-decode needs --view and --schedule thesis")]:
    rc, out, err = run("capture", "-o", "bad", *args)
    check(rc == 1 and err.count("\n") == 1 and message in err, "capture %s: %r" % (args, err))

# GigE Vision on loopback, killed in the middle.


def answering():
    try:
        probe = subprocess.run(["arv-tool-0.8", "-a", "127.0.0.1", "control", "Width"], capture_output=True, text=True)
    except FileNotFoundError:
        return None
    return "Width =" in probe.stdout


if answering():
    print("check failed: a GigE camera already answers on 127.0.0.1 (a fake camera left running?)")
    sys.exit(1)
fake = subprocess.Popen(["arv-fake-gv-camera-0.8", "-i", "127.0.0.1"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
# Whatever happens below, the fake camera does not outlive the test.
import atexit
atexit.register(lambda: fake.poll() is None and (fake.kill(), fake.wait()))
# Until it answers on the GigE Vision control port (not a fixed wait: a busy
# machine starts it slowly).
for attempt in range(40):
    time.sleep(0.25)
    state = answering()
    if state is None:  # no aravis-tools-cli: a fixed wait instead
        time.sleep(2.0)
        break
    if state:
        break
capture = subprocess.Popen([articulate, "capture", "--camera", "127.0.0.1", "-o", "gige", "--frames", "100000",
                            "--size", "320x240", "--rate", "50", "--timeout", "1"], cwd=work,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
time.sleep(2.5)
os.kill(fake.pid, signal.SIGKILL)
fake.wait()
try:
    out, err = capture.communicate(timeout=60)
except subprocess.TimeoutExpired:
    capture.kill()
    out, err = capture.communicate()
    check(False, "capture did not end after the camera was killed")
folder = os.path.join(work, "gige", "sequences", "capture")
session = json.load(open(os.path.join(folder, "capture.json"))) if os.path.exists(os.path.join(folder, "capture.json")) else {}
recorded = session.get("frames_recorded", 0)
print("GigE: %d frames before the kill; %s" % (recorded, err.strip().splitlines()[-1] if err.strip() else ""))
last = err.strip().splitlines()[-1] if err.strip() else ""
check(capture.returncode == 1 and last.startswith("articulate: error: 127.0.0.1: camera lost") and "capture.json says where it stopped" in last,
      "capture of a killed camera: %r" % err)
check(session.get("status") == "stopped" and session.get("stopped_at") == recorded and recorded > 20, "session: %r" % {k: session.get(k) for k in ("status", "stopped_at", "reason")})
complete = 0
for f in session.get("frames", []):
    path = os.path.join(folder, f["file"])
    image = png(path) if os.path.exists(path) else None
    complete += bool(image and image.GetDimensions()[:2] == (320, 240))
leftovers = [n for n in os.listdir(os.path.join(folder, "patterns")) if n.endswith(".part")] if os.path.isdir(folder) else []
check(complete == recorded and not leftovers, "%d of %d frames complete on disk, %d half-written" % (complete, recorded, len(leftovers)))

if failures:
    sys.exit(1)
