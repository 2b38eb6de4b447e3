"""The Model benchmark's peer: scikit-learn's randomized PCA on a matrix of
the sizes BenchmarkModel.cxx uses (frames x the mouth region's coordinates),
with the same structure (decaying modes, noise). Prints one JSON line."""
import json
import resource
import sys
import time

import numpy as np
from sklearn.decomposition import PCA

frames, vertices = int(sys.argv[1]), int(sys.argv[2])
region = 3 * (vertices // 3)  # the mouth region: a third of the vertices, 3 coordinates each
rng = np.random.default_rng(11)
modes = rng.standard_normal((60, region)) / np.sqrt(3 * vertices)
c = rng.standard_normal((frames, 60)) * (300.0 / (1.0 + np.arange(60)) ** 1.5)
x = c @ modes
x += 0.02 * rng.standard_normal(x.shape)
start = time.perf_counter()
PCA(n_components=50, svd_solver="randomized", iterated_power=2, random_state=0).fit(x)
seconds = time.perf_counter() - start
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1048576.0
print(json.dumps({"name": "sklearn PCA randomized (iterated_power=2)", "frames": frames, "coordinates": region,
                  "seconds": round(seconds, 2), "peak_gb_with_the_matrix": round(peak, 2)}))
