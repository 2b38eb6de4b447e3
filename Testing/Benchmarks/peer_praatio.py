"""Peer for the segment readers: praatio (the Python TextGrid library) reading
the same generated TextGrid files. Prints one JSON object per size."""
import json
import sys
import time

from praatio import textgrid


def best_time(path, repeats):
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        tg = textgrid.openTextgrid(path, includeEmptyIntervals=True)
        best = min(best, time.perf_counter() - t0)
    tier = tg.getTier(tg.tierNames[0])
    return best, len(tier.entries)


for arg in sys.argv[1:]:
    count, path = arg.split("=", 1)
    seconds, intervals = best_time(path, 5 if int(count) < 10000 else 3)
    if intervals != int(count):
        sys.exit("praatio read %d intervals of %s, expected %s" % (intervals, path, count))
    print(json.dumps({"name": "praatio/openTextgrid/%s" % count, "seconds": seconds}))
