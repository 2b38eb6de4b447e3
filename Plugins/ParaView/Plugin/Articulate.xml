<!-- The server-manager descriptions of Articulate's classes in ParaView: the
     readers of the files the toolkit writes and its main filters, each
     property with the class's own default (the class's header states it). -->
<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="ArticulateScanSequenceReader" class="vtkScanSequenceReader"
                 label="Articulate Scan Sequence Reader">
      <Documentation short_help="A scan sequence (.pvd + .vti frames), one frame a time step.">
        Reads the scan sequences articulate decode, simulate and preprocess write (sequences/ID/scans.pvd):
        each frame an image of 3D points with Valid, Texture and the scanner's arrays, read when its time
        is asked for.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files" />
        <Documentation>The collection (.pvd).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1">
        <TimeStepsInformationHelper />
      </DoubleVectorProperty>
      <Hints>
        <ReaderFactory extensions="pvd" file_description="Articulate scan sequence" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="ArticulateMorphableModelReader" class="vtkMorphableModelReader"
                 label="Articulate Morphable Model Reader">
      <Documentation short_help="The morphable model (model/model.vtp).">
        Reads the model articulate model writes: the mean face with its components, their standard
        deviations and the region's weights (thesis 8.4).
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files" />
        <Documentation>The model (.vtp).</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="vtp" file_description="Articulate morphable model" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="ArticulateCoefficientTableReader" class="vtkCoefficientTableReader"
                 label="Articulate Coefficient Table Reader">
      <Documentation short_help="A coefficient table (model/coefficients.tsv) or a synthesized trajectory.">
        Reads the rows Sequence, Frame, Time, a1...aN that articulate model and synthesize write.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files" />
        <Documentation>The table (.tsv).</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="tsv" file_description="Articulate coefficient table" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="ArticulateHoleFill" class="vtkHoleFillFilter" label="Articulate Hole Filling">
      <Documentation short_help="Fills a scan frame's small holes (thesis 7.2).">
        Fills the invalid pixels of holes up to MaximumHoleSize pixels, and the BorderWidth valid pixels
        around them. Biharmonic (the default): the surface of least curvature and Tension, the
        SoftBorderWidth valid pixels around the hole robust data (BorderNoise mm, RobustIterations);
        holes of CoarseHoleSize pixels or more solved at half resolution.
        Derivative smoothing (the thesis's): iterated smoothing of the surface's derivatives over a
        KernelSize window.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData" /></DataTypeDomain>
      </InputProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Derivative smoothing" />
          <Entry value="1" text="Biharmonic" />
        </EnumerationDomain>
      </IntVectorProperty>
      <DoubleVectorProperty name="Tension" command="SetTension" number_of_elements="1" default_values="1" />
      <IntVectorProperty name="SoftBorderWidth" command="SetSoftBorderWidth" number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="0" max="100" />
      </IntVectorProperty>
      <DoubleVectorProperty name="BorderNoise" command="SetBorderNoise" number_of_elements="1" default_values="1" />
      <IntVectorProperty name="RobustIterations" command="SetRobustIterations" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="0" max="100" />
      </IntVectorProperty>
      <IdTypeVectorProperty name="CoarseHoleSize" command="SetCoarseHoleSize" number_of_elements="1" default_values="2000" />
      <IntVectorProperty name="KernelSize" command="SetKernelSize" number_of_elements="1" default_values="9">
        <IntRangeDomain name="range" min="1" max="99" />
      </IntVectorProperty>
      <IntVectorProperty name="Iterations" command="SetIterations" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="0" max="1000" />
      </IntVectorProperty>
      <IdTypeVectorProperty name="MaximumHoleSize" command="SetMaximumHoleSize" number_of_elements="1" default_values="5000" />
      <IntVectorProperty name="BorderWidth" command="SetBorderWidth" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="0" max="100" />
      </IntVectorProperty>
    </SourceProxy>

    <SourceProxy name="ArticulateCylindricalProjection" class="vtkCylindricalProjection"
                 label="Articulate Cylindrical Projection">
      <Documentation short_help="An aligned scan frame as a map over (phi, h) around the head's axis (thesis 8.2).">
        Rasterizes the frame into MapSize cells over PhiRange x HeightRange: Radius, Texture, Valid and
        the scan pixel each cell samples. With AutomaticAxis the axis's origin is fitted to the frame.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData" /></DataTypeDomain>
      </InputProperty>
      <IntVectorProperty name="MapSize" command="SetMapSize" number_of_elements="2" default_values="320 320" />
      <DoubleVectorProperty name="PhiRange" command="SetPhiRange" number_of_elements="2"
                            default_values="-1.5707963267948966 1.5707963267948966" />
      <DoubleVectorProperty name="HeightRange" command="SetHeightRange" number_of_elements="2" default_values="0 0" />
      <DoubleVectorProperty name="AxisOrigin" command="SetAxisOrigin" number_of_elements="3" default_values="0 0 480" />
      <DoubleVectorProperty name="AxisDirection" command="SetAxisDirection" number_of_elements="3" default_values="0 -1 0" />
      <IntVectorProperty name="AutomaticAxis" command="SetAutomaticAxis" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
    </SourceProxy>

    <SourceProxy name="ArticulateOpticalFlow" class="vtkOpticalFlow" label="Articulate Optical Flow">
      <Documentation short_help="Dense flow from a source map to a target map (thesis 8.2).">
        Coarse-to-fine least-squares flow over the channels (Radius and Texture when none is given),
        with relaxation where the window has too little contrast. Output: the source map with the flow.
      </Documentation>
      <InputProperty name="Source" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData" /></DataTypeDomain>
      </InputProperty>
      <InputProperty name="Target" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData" /></DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="Channels" command="AddChannel" clean_command="RemoveAllChannels"
                            repeat_command="1" number_of_elements_per_command="2" element_types="2 1"
                            number_of_elements="0">
        <Documentation>Point arrays and their weights (none: Radius weighted 0.1 and Texture 1).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="PyramidLevels" command="SetPyramidLevels" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="8" />
      </IntVectorProperty>
      <IntVectorProperty name="PyramidType" command="SetPyramidType" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Gaussian" />
          <Entry value="1" text="Laplacian" />
        </EnumerationDomain>
      </IntVectorProperty>
      <IntVectorProperty name="WindowSize" command="SetWindowSize" number_of_elements="1" default_values="5" />
      <IntVectorProperty name="Iterations" command="SetIterations" number_of_elements="1" default_values="5">
        <IntRangeDomain name="range" min="1" max="100" />
      </IntVectorProperty>
      <IntVectorProperty name="FinestIterations" command="SetFinestIterations" number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="0" max="100" />
        <Documentation>Warping iterations on the finest level after coarser ones (0: Iterations).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumContrast" command="SetMinimumContrast" number_of_elements="1" default_values="0.01" />
      <IntVectorProperty name="RelaxationSweeps" command="SetRelaxationSweeps" number_of_elements="1" default_values="30">
        <IntRangeDomain name="range" min="0" max="100000" />
      </IntVectorProperty>
      <DoubleVectorProperty name="Smoothness" command="SetSmoothness" number_of_elements="1" default_values="0.3">
        <Documentation>The combined local-global flow's smoothness weight (0: the thesis's local solve and relaxation).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SmoothingSweeps" command="SetSmoothingSweeps" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="1" max="10000" />
      </IntVectorProperty>
      <DoubleVectorProperty name="MaximumStep" command="SetMaximumStep" number_of_elements="1" default_values="1" />
      <IntVectorProperty name="CandidateDistance" command="SetCandidateDistance" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="1" max="64" />
      </IntVectorProperty>
      <IntVectorProperty name="CandidateSteps" command="SetCandidateSteps" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="0" max="6" />
      </IntVectorProperty>
      <DoubleVectorProperty name="CandidateMargin" command="SetCandidateMargin" number_of_elements="1" default_values="0.5" />
      <DoubleVectorProperty name="DataScale" command="SetDataScale" number_of_elements="1" default_values="0" />
      <DoubleVectorProperty name="SmoothnessScale" command="SetSmoothnessScale" number_of_elements="1" default_values="0" />
      <DoubleVectorProperty name="EdgeScale" command="SetEdgeScale" number_of_elements="1" default_values="0" />
      <DoubleVectorProperty name="GradientConstancy" command="SetGradientConstancy" number_of_elements="1" default_values="0">
        <Documentation>Gradient constancy's weight: for photographs (e.g. 1), not for the face maps.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MedianSize" command="SetMedianSize" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="15" />
      </IntVectorProperty>
    </SourceProxy>

    <SourceProxy name="ArticulateModelReconstruction" class="vtkModelReconstruction"
                 label="Articulate Model Reconstruction">
      <Documentation short_help="Faces from coefficients, s = mean + sum a_k u_k (thesis Eq. 8.15), over time.">
        Input Model: the morphable model; input Coefficients: a coefficient table or trajectory. Each row's
        time is a time step; the output is the model's mesh with that row's shape.
      </Documentation>
      <InputProperty name="Model" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
      </InputProperty>
      <InputProperty name="Coefficients" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkTable" /></DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="SequenceId" command="SetSequenceId" number_of_elements="1" default_values="">
        <Documentation>The sequence whose rows are reconstructed (empty: every row).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1">
        <TimeStepsInformationHelper />
      </DoubleVectorProperty>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
