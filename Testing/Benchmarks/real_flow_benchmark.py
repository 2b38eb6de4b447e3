"""Optical flow on a real image pair: ours (vtkOpticalFlow) against OpenCV's
DIS (MEDIUM preset) and Farneback, same images, same run.

The pair is the Middlebury 2014 Motorcycle stereo pair that scikit-image
ships (skimage.data.stereo_motorcycle(), 741 x 500, left and right views and
the left view's disparity). The left view's true flow to the right one is
(-disparity, 0); pixels without a finite disparity are left out.

Usage: python real_flow_benchmark.py [REPEATS]   (the venv of run.sh:
scikit-image, opencv-python; Debian's VTK and our build's Python modules on
PYTHONPATH). Prints mean end-point error (px), the share of pixels more than
3 px off, and the time of one flow on the calling thread's core.
"""
import sys
import time

import cv2
import numpy as np
import skimage.data
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import vtkImageData

from articulate import vtkOpticalFlow


def to_image(grey):
    """A top-first 8-bit image as vtkImageData (row 0 at the bottom)."""
    h, w = grey.shape
    image = vtkImageData()
    image.SetDimensions(w, h, 1)
    scalars = numpy_support.numpy_to_vtk(np.ascontiguousarray(grey[::-1]).ravel().astype(np.float32), deep=True)
    scalars.SetName("Intensity")
    image.GetPointData().SetScalars(scalars)
    return image


def ours(a, b, form=None):
    flow = vtkOpticalFlow()
    flow.SetInputData(0, to_image(a))
    flow.SetInputData(1, to_image(b))
    if form == "map":
        flow.SetToMapForm()
    elif form == "thesis":
        flow.SetToThesisForm()
    elif form == "photograph":
        flow.SetToPhotographForm()
    flow.Update()
    h, w = a.shape
    uv = numpy_support.vtk_to_numpy(flow.GetOutput().GetPointData().GetArray("Flow")).reshape(h, w, 2)[::-1]
    # VTK order has v upwards; images have y downwards.
    return np.dstack([uv[..., 0], -uv[..., 1]]), flow


def errors(flow, truth, known):
    d = np.hypot(flow[..., 0] - truth[..., 0], flow[..., 1] - truth[..., 1])[known]
    return d.mean(), (d > 3).mean()


def seconds(f, repeats):
    f()
    t0 = time.perf_counter()
    for _ in range(repeats):
        f()
    return (time.perf_counter() - t0) / repeats


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    cv2.setNumThreads(1)
    left, right, disparity = skimage.data.stereo_motorcycle()
    a = cv2.cvtColor(left, cv2.COLOR_RGB2GRAY)
    b = cv2.cvtColor(right, cv2.COLOR_RGB2GRAY)
    known = np.isfinite(disparity)
    truth = np.dstack([-np.where(known, disparity, 0), np.zeros_like(disparity)])
    print("Motorcycle (Middlebury 2014, skimage), %dx%d, %d pixels with a true flow, |flow| mean %.2f px, max %.1f"
          % (a.shape[1], a.shape[0], known.sum(), np.abs(truth[..., 0])[known].mean(), np.abs(truth[..., 0])[known].max()))
    rows = []
    for form, name in ((None, "ours (default: automatic)"), ("map", "ours (the maps' form)"),
                       ("photograph", "ours (photographs)"), ("thesis", "ours (thesis's form)")):
        flow, _ = ours(a, b, form)
        rows.append((name, flow, seconds(lambda: ours(a, b, form), repeats)))
    dis = cv2.DISOpticalFlow_create(cv2.DISOPTICAL_FLOW_PRESET_MEDIUM)
    rows.append(("DIS MEDIUM", dis.calc(a, b, None), seconds(lambda: dis.calc(a, b, None), repeats)))
    farneback = lambda: cv2.calcOpticalFlowFarneback(a, b, None, 0.5, 3, 15, 3, 5, 1.2, 0)
    rows.append(("Farneback", farneback(), seconds(farneback, repeats)))
    print("%-26s %10s %12s %10s" % ("flow", "EPE (px)", "> 3 px", "ms"))
    for name, f, s in rows:
        epe, bad = errors(f, truth, known)
        print("%-26s %10.2f %11.1f%% %10.1f" % (name, epe, 100 * bad, 1e3 * s))


if __name__ == "__main__":
    main()
