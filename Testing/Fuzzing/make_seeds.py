#!/usr/bin/env python3
"""Writes the seed inputs of the fuzz targets into Corpus/<target>/.

Usage: make_seeds.py BUILD   (BUILD holds bin/articulate and the test outputs)

Each seed is a small file as the toolkit writes or reads it, prefixed by the
selector byte its target reads first (see each Fuzz*.cxx). The seeds are
committed; crashes the fuzzer finds are added beside them as regressions.
"""
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

here = os.path.dirname(os.path.abspath(__file__))
build = os.path.abspath(sys.argv[1])
core_tests = os.path.join(build, "Modules/Core/Testing/Cxx")


def seed(target, name, data, selector=None):
    folder = os.path.join(here, "Corpus", target)
    os.makedirs(folder, exist_ok=True)
    if isinstance(data, str):
        data = data.encode("utf-8")
    if selector is not None:
        data = bytes([selector]) + data
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data)


def read(path):
    with open(path, "rb") as f:
        return f.read()


# ------------------------------------------------------------ segments
# Selector: 0 guess (.txt), 1 guess (.TextGrid), 2 guess (.lab), 3 TSV,
# 4 TextGrid, 5 CTM, 6 HTK, 7 Festival, 8 Sphinx.
for name, selector in [("roundtrip.tsv", 3), ("confidence.tsv", 3), ("roundtrip.ctm", 5),
                       ("roundtrip.htk.lab", 6), ("roundtrip.festival.lab", 7), ("roundtrip.seg", 8),
                       ("roundtrip-long.TextGrid", 4), ("roundtrip-utf16.TextGrid", 1), ("latin1.tsv", 0)]:
    path = os.path.join(core_tests, name)
    if os.path.exists(path):
        seed("SegmentFiles", name, read(path), selector)
seed("SegmentFiles", "short.TextGrid", 'File type = "ooTextFile"\nObject class = "TextGrid"\n\n0\n0.5\n<exists>\n1\n'
     '"IntervalTier"\n"phones"\n0\n0.5\n2\n0\n0.2\n"sil"\n0.2\n0.5\n"AA"\n', 4)

# ------------------------------------------------------------ corpus files
sim = tempfile.mkdtemp()
try:
    subprocess.run([os.path.join(build, "bin/articulate"), "simulate", "-o", sim + "/s", "--count", "1",
                    "--size", "64x48"], check=True, stdout=subprocess.DEVNULL)
    s = sim + "/s"
    seed("CorpusFiles", "corpus.json", read(s + "/corpus.json"), 0)
    seed("CorpusFiles", "calibration.json", read(s + "/calibration.json"), 1)
    seed("CorpusFiles", "face-shape.json", read(s + "/truth/face-shape.json"), 3)
    pvd = read(s + "/sequences/short-01/scans.pvd").decode()
    head = "\n".join(pvd.splitlines()[:6] + ["  </Collection>", "</VTKFile>", ""])
    seed("CollectionFiles", "scans.pvd", head)
finally:
    shutil.rmtree(sim)
stack = os.path.join(build, "Modules/Acquisition/Testing/Cxx/stack-black/patterns.json")
if os.path.exists(stack):
    seed("CorpusFiles", "patterns-stack.json", read(stack), 2)
seed("CorpusFiles", "patterns-object.json", read(os.path.join(here, "../../Data/patterns/kamino410-object2.json")), 2)

# ------------------------------------------------------------ tables
seed("TableFiles", "table.tsv", "# comment\nframe\ttime\tvalue\n0\t0\t1.5\n1\t0.025\t\n", 0)
seed("TableFiles", "labels.tsv", "Frame\tTime\tPhoneme\tIsViseme\tKept\n0\t0\tSIL\t0\t1\n1\t0.025\tAA\t1\t1\n"
     "2\t0.05\tAA\t0\t0\n", 1)
seed("TableFiles", "coefficients.tsv", "frame\ttime\tsequence\tphoneme\tc0\tc1\n0\t0\tshort-01\tSIL\t0.5\t-1\n"
     "1\t0.025\tshort-01\tAA\t1e-3\t2\n", 2)

# ------------------------------------------------------------ flow
w, h = 3, 2
flo = struct.pack("<fii", 202021.25, w, h) + struct.pack("<%df" % (2 * w * h), *[0.5 * k for k in range(2 * w * h)])
seed("FlowFiles", "flow.flo", flo)

# ------------------------------------------------------------ raw frames
# Selector bytes: width-1 (low nibble) | 0x10 interleaved | 0x20 big-endian |
# header/4 (top two bits); height-1 (low nibble) | 0x10 other order.
w, h = 4, 3
n = w * h
planar = bytes(range(n)) + bytes([0, 1] * (n // 2)) + struct.pack("<%df" % (3 * n), *[float(k) for k in range(3 * n)])
seed("RawScanFiles", "planar.raw", bytes([w - 1, h - 1]) + planar)
record = b"".join(bytes([k, k % 2]) + struct.pack(">fff", k, -k, 600.0 + k) for k in range(n))
seed("RawScanFiles", "interleaved-big.raw", bytes([(w - 1) | 0x30, h - 1]) + record)


# ------------------------------------------------------------ PNG
def png(width, height, depth, colour, rows):
    def chunk(kind, payload):
        return struct.pack(">I", len(payload)) + kind + payload + struct.pack(">I", zlib.crc32(kind + payload))
    raw = b"".join(b"\0" + r for r in rows)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, depth, colour, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


seed("PNGFiles", "grey8.png", png(4, 3, 8, 0, [bytes([16 * r + c for c in range(4)]) for r in range(3)]), 1)
seed("PNGFiles", "grey16.png", png(2, 2, 16, 0, [b"\x01\x00\xff\xff", b"\x80\x00\x00\x10"]), 1)
seed("PNGFiles", "rgb8.png", png(2, 2, 8, 2, [bytes(range(6)), bytes(range(6, 12))]), 0)
print("seeds written under", os.path.join(here, "Corpus"))
