"""The peer of the LLE benchmark: scikit-learn's LocallyLinearEmbedding
(method="standard") on the same points, with the same k, d and reg, timed;
with our embedding given, the Procrustes disparity between the two
(scipy.spatial.procrustes: both standardized, the best rotation, reflection
and scale; 0 is identical). Prints one JSON line.

  peer_sklearn_lle.py POINTS.csv K D SOLVER [OURS.csv]   (SOLVER: dense | arpack)
"""
import json
import sys
import time

import numpy
from scipy.spatial import procrustes
from sklearn.manifold import LocallyLinearEmbedding

points_file, k, d, solver = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
points = numpy.loadtxt(points_file, delimiter=",", skiprows=1)
lle = LocallyLinearEmbedding(n_neighbors=k, n_components=d, reg=1e-3, method="standard", eigen_solver=solver,
                             random_state=0)
start = time.perf_counter()
theirs = lle.fit_transform(points)
seconds = time.perf_counter() - start
result = {"name": "sklearn/%s/%d" % (solver, len(points)), "seconds": seconds}
if len(sys.argv) > 5:
    ours = numpy.loadtxt(sys.argv[5], delimiter=",", skiprows=1).reshape(len(points), d)
    result["procrustes_disparity"] = procrustes(ours, theirs)[2]
print(json.dumps(result))
