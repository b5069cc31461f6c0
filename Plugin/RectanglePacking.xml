<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- Python name (paraview.simple): RectanglePacking. Property Python names are the labels
         without spaces, that is, the C++ property names. -->
    <SourceProxy name="RectanglePacking"
                 class="vtkRectanglePacking"
                 label="Rectangle Packing">
      <Documentation
        short_help="Close packing of anisotropic rectangular cells over a planar domain."
        long_help="Packs anisotropic rectangular cells over a planar domain (steps 1 to 4 of Shimada, Yamada and Itoh's anisotropic quad meshing method) and outputs one rectangle and one node per packed cell.">
        Packs rectangular cells, sized and oriented by a metric, as closely as possible over a
        planar domain (a dataset in a plane z = constant; other datasets than polygonal data are
        read as their vertices, lines, polygons and strips). The input is either polygonal cells
        covering the domain (a background mesh over which the metric is interpolated) or closed
        polylines only (their even-odd nesting gives the domain with its holes; a metric given at
        their points, and at optional vertex cells inside, is spread over the domain by Laplacian
        smoothing). The metric is given by a tensor array, by a direction, a base size and an
        aspect ratio, or uniformly. The metric convention is M = sum_i e_i e_i^T / h_i^2, with h_i
        the edge length of the final quads along e_i; cells are packed at twice that size.
        Output: one rectangle polygon per node and the node as a vertex cell; point data "Size"
        (packed short side), "AspectRatio" and "Kind" (0 corner, 1 boundary, 2 interior); cell
        data the same plus "CellType" (0 rectangle, 1 node); field data "PackingStatistics".
        Errors give an empty output and a message.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <!-- Optional: the filter stays available without any array (Uniform mode); these only
             filter the array lists below by number of components. -->
        <InputArrayDomain name="input_tensor" attribute_type="point" number_of_components="6,9"
                          optional="1"/>
        <InputArrayDomain name="input_vector" attribute_type="point" number_of_components="3"
                          optional="1"/>
        <InputArrayDomain name="input_scalar" attribute_type="point" number_of_components="1"
                          optional="1"/>
        <!-- The mesher's regions (a cell array). -->
        <InputArrayDomain name="input_cell_scalar" attribute_type="cell"
                          number_of_components="1" optional="1"/>
        <Documentation>
          A dataset in a plane z = constant: polygonal cells covering the domain, or closed
          polylines bounding it (with optional vertex cells carrying metric samples inside). An
          unstructured grid (the mesher's own output, a solution's mesh) or an image is read as
          its vertices, lines, polygons (pixels as quads) and triangle strips; 3D and
          higher-order cells are an error.
        </Documentation>
      </InputProperty>

      <!-- ============================== Metric ============================== -->
      <IntVectorProperty name="MetricMode"
                         label="Metric Mode"
                         command="SetMetricMode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Uniform"/>
          <Entry value="1" text="Tensor"/>
          <Entry value="2" text="Direction/Size/Aspect"/>
        </EnumerationDomain>
        <Documentation>
          How the metric is given. Uniform: constant size, aspect ratio and angle of the long side.
          Tensor: a point-data tensor array (9 components, or 6 in VTK's symmetric order
          XX YY ZZ XY YZ XZ), of which only the in-plane 2x2 block is read.
          Direction/Size/Aspect: the paper's specification, a direction array (the minor axis,
          along which cells are short), a base size along it and an aspect ratio &gt;= 1 (arrays or
          constants); across the direction the size is base size times aspect ratio.
        </Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="TensorArray"
                            label="Tensor Array"
                            command="SetTensorArray"
                            number_of_elements="1">
        <ArrayListDomain name="array_list" attribute_type="Tensors"
                         input_domain_name="input_tensor">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="MetricMode" value="1"/>
        </Hints>
        <Documentation>
          Tensor mode: the point-data array holding the metric M (9 components, or 6 in VTK's
          symmetric order XX YY ZZ XY YZ XZ). Only the in-plane 2x2 block is read; it must be
          symmetric positive definite.
        </Documentation>
      </StringVectorProperty>

      <StringVectorProperty name="DirectionArray"
                            label="Direction Array"
                            command="SetDirectionArray"
                            number_of_elements="1">
        <ArrayListDomain name="array_list" attribute_type="Vectors"
                         input_domain_name="input_vector">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="MetricMode" value="2"/>
        </Hints>
        <Documentation>
          Direction/Size/Aspect mode: the point-data vector array (3 components) giving the minor
          axis X2, the direction along which cells are short (the base size).
        </Documentation>
      </StringVectorProperty>

      <StringVectorProperty name="SizeArray"
                            label="Size Array"
                            command="SetSizeArray"
                            number_of_elements="1"
                            default_values="(constant)">
        <ArrayListDomain name="array_list" attribute_type="Scalars"
                         input_domain_name="input_scalar" none_string="(constant)">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="MetricMode" value="2"/>
        </Hints>
        <Documentation>
          Direction/Size/Aspect mode: the point-data scalar array of the base size (final edge
          length along the direction). "(constant)" uses Uniform Size instead.
        </Documentation>
      </StringVectorProperty>

      <StringVectorProperty name="AspectRatioArray"
                            label="Aspect Ratio Array"
                            command="SetAspectRatioArray"
                            number_of_elements="1"
                            default_values="(constant)">
        <ArrayListDomain name="array_list" attribute_type="Scalars"
                         input_domain_name="input_scalar" none_string="(constant)">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="MetricMode" value="2"/>
        </Hints>
        <Documentation>
          Direction/Size/Aspect mode: the point-data scalar array of the aspect ratio (long side
          over short side, &gt;= 1). "(constant)" uses Uniform Aspect Ratio instead.
        </Documentation>
      </StringVectorProperty>

      <!-- ============================== Sizing ============================== -->
      <DoubleVectorProperty name="UniformSize"
                            label="Uniform Size"
                            command="SetUniformSize"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="CompositeDecorator">
            <Expression type="or">
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="MetricMode" value="0"/>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="MetricMode" value="2"/>
            </Expression>
          </PropertyWidgetDecorator>
        </Hints>
        <Documentation>
          Constant final edge length along the short side (base size), used in Uniform mode and in
          Direction/Size/Aspect mode when Size Array is "(constant)". 0 means automatic: 1/30 of
          the diagonal of the domain's bounding box.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="UniformAspectRatio"
                            label="Uniform Aspect Ratio"
                            command="SetUniformAspectRatio"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="1" max="1e6"/>
        <Hints>
          <PropertyWidgetDecorator type="CompositeDecorator">
            <Expression type="or">
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="MetricMode" value="0"/>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="MetricMode" value="2"/>
            </Expression>
          </PropertyWidgetDecorator>
        </Hints>
        <Documentation>
          Constant aspect ratio (long side over short side, &gt;= 1), used in Uniform mode and in
          Direction/Size/Aspect mode when Aspect Ratio Array is "(constant)".
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="UniformAngle"
                            label="Uniform Angle"
                            command="SetUniformAngle"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="-360" max="360"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="MetricMode" value="0"/>
        </Hints>
        <Documentation>
          Uniform mode: angle of the long side with the x axis, in degrees.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="SizeScale"
                            label="Size Scale"
                            command="SetSizeScale"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="1e-6" max="1e6"/>
        <Documentation>
          Multiplies every requested size, whatever the mode (scales the metric by
          1/SizeScale^2).
        </Documentation>
      </DoubleVectorProperty>

      <!-- ============================== Packing ============================== -->
      <DoubleVectorProperty name="FeatureAngle"
                            label="Feature Angle"
                            command="SetFeatureAngle"
                            number_of_elements="1"
                            default_values="30">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>
          Boundary vertices whose turning angle exceeds this (degrees) are corners and become
          nodes. Those turning by more than the Maximum Boundary Turn are corners whatever this
          is.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="InitialConfiguration"
                         label="Initial Configuration"
                         command="SetInitialConfiguration"
                         number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Lattice"/>
          <Entry value="1" text="Quadtree"/>
          <Entry value="2" text="Phase lattice"/>
        </EnumerationDomain>
        <Documentation>
          Initial configuration of the interior nodes before the dynamic simulation. Lattice:
          frontal insertion along the metric axes. Quadtree: the paper's choice. Phase lattice
          (default): the lattice of a periodic global parametrization of the metric's axes, which
          leaves no seams where frontal insertion's fronts meet out of step; it falls back to
          Lattice where the metric is isotropic somewhere or uniform, or the domain is too fine
          for its grid (PackingStatistics' PhaseLattice says which).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Seed"
                         command="SetSeed"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <Documentation>
          Seed of the packing, which is deterministic for a given seed.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="MaximumNumberOfIterations"
                         label="Maximum Number Of Iterations"
                         command="SetMaximumNumberOfIterations"
                         number_of_elements="1"
                         default_values="200"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="100000"/>
        <Documentation>
          Maximum number of steps of the dynamic simulation that relaxes the nodes.
        </Documentation>
      </IntVectorProperty>

      <IdTypeVectorProperty name="MaximumNumberOfNodes"
                            label="Maximum Number Of Nodes"
                            command="SetMaximumNumberOfNodes"
                            number_of_elements="1"
                            default_values="5000000"
                            panel_visibility="advanced">
        <Documentation>
          Safety limit: packing stops with an error, before allocating anything, when the
          predicted number of nodes exceeds this.
        </Documentation>
      </IdTypeVectorProperty>

      <DoubleVectorProperty name="MaximumBoundaryTurn"
                            label="Maximum Boundary Turn"
                            command="SetMaximumBoundaryTurn"
                            number_of_elements="1"
                            default_values="50"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="5" max="180"/>
        <Documentation>
          Largest turning of the boundary over one boundary cell, in degrees: where the boundary
          curves faster, it gets more (shorter) cells than the metric asks for, so that the chords
          stay close to the curve. 180 turns the rule off.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="BoundarySagittaRatio"
                            label="Boundary Sagitta Ratio"
                            command="SetBoundarySagittaRatio"
                            number_of_elements="1"
                            default_values="0.5"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="2"/>
        <Documentation>
          Thin cells along curved walls: the cells are shortened along the boundary so that a chord
          of two cells leaves the wall by at most this fraction of the cells' height there; the
          limit grows back by a tenth of the distance from the wall. Without it the quads at such
          a wall fold once the sagitta nears their height where the wall bulges into the domain (a
          hole, an airfoil), and shear where it bulges out (a pipe). The output metric is the
          limited one. 0 turns it off. Where quads fold at the boundary all the same (cells
          oblique to a curved wall), the quad mesher halves it, up to three times, with a warning
          (the ratio used is in the CurvatureLimit field data).
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="OrientIsotropicRegions"
                         label="Orient Isotropic Regions"
                         command="SetOrientIsotropicRegions"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Where the metric is isotropic it has no axes: give such regions the axes of a smooth
          cross field, fixed by the metric's axes where it has them and by the boundary's tangent
          elsewhere, so that the cells there follow the walls and the layers around them. Off:
          they follow the x axis or rounding noise.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="InterpolateScatteredMetric"
                         label="Interpolate Scattered Metric"
                         command="SetInterpolateScatteredMetric"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          For a domain given as closed loops with the metric at their points and at vertex cells:
          interpolate it linearly over the Delaunay triangulation of those points, each point's
          tensor exact. Off: spread it over a 128 x 128 grid by Laplacian smoothing (the paper's
          method), which blurs dense data and cannot resolve layers thinner than the grid.
        </Documentation>
      </IntVectorProperty>

      <!-- ============================== Periodic ============================== -->
      <DoubleVectorProperty name="PeriodicTranslation1"
                            label="Periodic Translation 1"
                            command="SetPeriodicTranslation1"
                            number_of_elements="2"
                            default_values="0 0">
        <Documentation>
          Periodic boundaries: a translation (dx, dy), in the input's units, that pairs every
          boundary curve (the boundary between two corners) with the curve that is it
          translated, their points matching one for one. The translated curve gets the nodes of
          the other, translated; the mesh's point array PeriodicSource names each of its points'
          source, and the Gmsh writer writes the pairs as a $Periodic section. (0, 0): none.
          With a Region Array (the mesher), the regions must meet both curves at the same
          places.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="PeriodicTranslation2"
                            label="Periodic Translation 2"
                            command="SetPeriodicTranslation2"
                            number_of_elements="2"
                            default_values="0 0">
        <Documentation>
          A second periodic translation, for a cell periodic both ways (its corners then all
          name one master). (0, 0): none.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="PeriodicRotation"
                            label="Periodic Rotation"
                            command="SetPeriodicRotation"
                            number_of_elements="3"
                            default_values="0 0 0">
        <Documentation>
          Periodic boundaries by a rotation: the centre (x, y) and the angle in degrees
          (counter-clockwise) that map one boundary curve onto another, such as the two sides
          of a sector of a rotor. Angle 0: none.
        </Documentation>
      </DoubleVectorProperty>

      <!-- ============================== Output ============================== -->
      <IntVectorProperty name="OutputRectangles"
                         label="Output Rectangles"
                         command="SetOutputRectangles"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Also output the packed rectangles (polygons). Off gives only the node vertices.
        </Documentation>
      </IntVectorProperty>

      <PropertyGroup label="Metric">
        <Property name="MetricMode"/>
        <Property name="TensorArray"/>
        <Property name="DirectionArray"/>
        <Property name="SizeArray"/>
        <Property name="AspectRatioArray"/>
      </PropertyGroup>
      <PropertyGroup label="Sizing">
        <Property name="UniformSize"/>
        <Property name="UniformAspectRatio"/>
        <Property name="UniformAngle"/>
        <Property name="SizeScale"/>
        <Property name="BoundarySagittaRatio"/>
        <Property name="OrientIsotropicRegions"/>
        <Property name="InterpolateScatteredMetric"/>
      </PropertyGroup>
      <PropertyGroup label="Packing">
        <Property name="FeatureAngle"/>
        <Property name="MaximumBoundaryTurn"/>
        <Property name="InitialConfiguration"/>
        <Property name="Seed"/>
        <Property name="MaximumNumberOfIterations"/>
        <Property name="MaximumNumberOfNodes"/>
      </PropertyGroup>
      <PropertyGroup label="Periodic Boundaries">
        <Property name="PeriodicTranslation1"/>
        <Property name="PeriodicTranslation2"/>
        <Property name="PeriodicRotation"/>
      </PropertyGroup>
      <PropertyGroup label="Output">
        <Property name="OutputRectangles"/>
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="Anisotropic Quad Meshing"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
