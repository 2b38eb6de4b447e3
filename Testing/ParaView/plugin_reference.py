"""Run by Debian's python3 on the toolkit's own build (Debian's VTK 9.1): the
pipeline that plugin_in_paraview.py runs in ParaView through the plugin, with
the same settings, its outputs written as the reference.
  python3 plugin_reference.py DEMO OUT_DIR"""
import json
import os
import sys

import articulate
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter, vtkXMLPolyDataWriter

import plugin_pipeline as settings

demo, out = sys.argv[1], sys.argv[2]


def at(algorithm, time):
    algorithm.UpdateTimeStep(time)
    copy = algorithm.GetOutputDataObject(0).NewInstance()
    copy.DeepCopy(algorithm.GetOutputDataObject(0))
    return copy


def write(data, name):
    writer = vtkXMLPolyDataWriter() if data.IsA("vtkPolyData") else vtkXMLImageDataWriter()
    writer.SetInputData(data)
    writer.SetFileName(os.path.join(out, name))
    if not writer.Write():
        sys.exit("cannot write " + name)


scans = articulate.vtkScanSequenceReader()
scans.SetFileName(os.path.join(demo, settings.SCANS))
scans.UpdateInformation()
steps = scans.GetOutputInformation(0).Get(vtkStreamingDemandDrivenPipeline.TIME_STEPS())
fill = articulate.vtkHoleFillFilter()
fill.SetInputConnection(scans.GetOutputPort())
fill.SetMaximumHoleSize(settings.MAXIMUM_HOLE_SIZE)
write(at(fill, steps[settings.FRAME]), "hole-fill.vti")

aligned = articulate.vtkScanSequenceReader()
aligned.SetFileName(os.path.join(demo, settings.ALIGNED))
maps = []
for frame in (settings.FRAME, settings.FRAME + 1):
    projection = articulate.vtkCylindricalProjection()
    projection.SetInputConnection(aligned.GetOutputPort())
    projection.SetMapSize(*settings.MAP_SIZE)
    maps.append(at(projection, steps[frame]))
write(maps[0], "map.vti")
flow = articulate.vtkOpticalFlow()
flow.SetInputData(0, maps[0])
flow.SetInputData(1, maps[1])
flow.SetPyramidLevels(settings.PYRAMID_LEVELS)
flow.Update()
write(flow.GetOutput(), "flow.vti")

model = articulate.vtkMorphableModelReader()
model.SetFileName(os.path.join(demo, settings.MODEL))
table = articulate.vtkCoefficientTableReader()
table.SetFileName(os.path.join(demo, settings.COEFFICIENTS))
faces = articulate.vtkModelReconstruction()
faces.SetInputConnection(0, model.GetOutputPort())
faces.SetInputConnection(1, table.GetOutputPort())
faces.SetSequenceId(settings.SEQUENCE)
write(at(faces, settings.FACE_TIME), "face.vtp")
# The classes' own defaults, which the plugin's XML must repeat.
defaults = {}
for name, properties in settings.DEFAULTS.items():
    algorithm = getattr(articulate, name)()
    defaults[name] = {p: (list(v) if isinstance(v, tuple) else [v]) for p in properties
                      for v in [getattr(algorithm, "Get" + p)()]}
json.dump(defaults, open(os.path.join(out, "defaults.json"), "w"), indent=1)
print("reference written: %d scan frames" % len(steps))
