"""The settings both sides of the plugin test use (plugin_reference.py in the
toolkit's build, plugin_in_paraview.py in ParaView): the demo's files, the
frame, and the parameters set away from their defaults."""
SCANS = "sequences/short-01/scans.pvd"
ALIGNED = "preprocessed/short-01/scans.pvd"
MODEL = "model/model.vtp"
COEFFICIENTS = "model/coefficients.tsv"
SEQUENCE = "short-01"
FRAME = 10
MAXIMUM_HOLE_SIZE = 800
MAP_SIZE = (64, 64)
PYRAMID_LEVELS = 3
FACE_TIME = 0.5
# The properties whose XML defaults are checked against the class's getters.
DEFAULTS = {
    "vtkHoleFillFilter": ("Method", "Tension", "SoftBorderWidth", "BorderNoise", "RobustIterations", "KernelSize",
                          "Iterations", "MaximumHoleSize", "BorderWidth"),
    "vtkCylindricalProjection": ("MapSize", "PhiRange", "HeightRange", "AxisOrigin", "AxisDirection", "AutomaticAxis"),
    "vtkOpticalFlow": ("PyramidLevels", "PyramidType", "WindowSize", "Iterations", "MinimumContrast", "RelaxationSweeps"),
}
