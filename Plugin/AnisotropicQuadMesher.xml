<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- Python name: AnisotropicQuadMesher. It inherits every property of RectanglePacking (the
         metric, sizing and packing groups) and adds the conversion options and the output mode. -->
    <SourceProxy name="AnisotropicQuadMesher"
                 class="vtkAnisotropicQuadMesher"
                 label="Anisotropic Quad Mesher"
                 base_proxygroup="filters"
                 base_proxyname="RectanglePacking">
      <Documentation
        short_help="Anisotropic all-quad mesh of a planar domain whose elements follow a metric."
        long_help="Meshes a planar domain with quads whose size, stretching and direction follow a metric tensor field, by close packing of rectangular cells (Shimada, Yamada and Itoh).">
        Packs rectangular cells sized and oriented by the metric (as Rectangle Packing), connects
        their centres by a triangulation constrained by the boundary and Delaunay in the metric,
        merges triangle pairs into quads by a score measured in metric space and splits every element
        into quads, then aligns the edges with the metric's axes and smooths, without ever lowering
        the worst metric quality below 0.5 (or below its value, if lower). Output port 0: the mesh
        (counter-clockwise VTK_QUAD cells in the default mode), with the metric tensor as point
        data "Metric" (9 components; ZZ is the larger in-plane eigenvalue) and "BoundaryLoop" (0
        inside, k on the k-th boundary loop by decreasing area, as the Gmsh writer's groups
        boundary_k: for a connected domain 1 is the outer boundary; Find Data on it selects a
        boundary's points for boundary conditions) and "BoundaryCurve" (0 inside; at a boundary
        point, the curve of the edge leaving it, the curves being the loops' pieces between the
        input's corners (Feature Angle, Maximum Boundary Turn), numbered loop by loop from each
        loop's lowest corner, as the Gmsh
        writer's groups curve_c: a rectangle's bottom, right, top and left are 1 to 4),
        per-cell quality arrays ("MetricScaledJacobian", "PhysicalScaledJacobian",
        "EdgeLengthRatio", "Alignment") and field data "MeshQuality" and "MeshValidity". Output
        port 1: the packed cells. The mesh always passes the validity check: an invalid result is
        an error, never an output.
      </Documentation>
      <OutputPort name="Mesh" index="0"/>
      <OutputPort name="Packed Cells" index="1"/>

      <IntVectorProperty name="OutputMode"
                         label="Output Mode"
                         command="SetOutputMode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="All Quad"/>
          <Entry value="1" text="Quad Dominant"/>
          <Entry value="2" text="Triangles"/>
        </EnumerationDomain>
        <Documentation>
          The stage written to the mesh port: the all-quad mesh (default), the quad-dominant mesh
          of merged triangle pairs, or the anisotropic triangulation (the paper's Figures 10 and 11,
          c and d).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputCellType"
                         label="Output Cell Type"
                         command="SetOutputCellType"
                         number_of_elements="1"
                         default_values="9">
        <EnumerationDomain name="enum">
          <Entry value="9" text="Linear Quad"/>
          <Entry value="23" text="Quadratic Quad (8 nodes)"/>
          <Entry value="28" text="Biquadratic Quad (9 nodes)"/>
        </EnumerationDomain>
        <Documentation>
          The all-quad mesh's cells: linear quads (default), or second-order quads for finite
          elements on curved boundaries, with a node at the middle of every edge (on the input
          boundary for boundary edges, half way along it between the edge's ends) and, for 9
          nodes, at the centre. Quadratic cells need the All Quad output mode.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="RegionArray"
                            label="Region Array"
                            command="SetRegionArray"
                            number_of_elements="1"
                            default_values="(none)">
        <ArrayListDomain name="array_list" attribute_type="Scalars"
                         input_domain_name="input_cell_scalar" none_string="(none)">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          Material interfaces: a cell array of the input's polygonal cells whose whole numbers
          label regions (materials). Every output cell lies in one region and carries its label
          in the cell array "Region"; the mesh follows the interfaces between regions (their
          nodes shared, their ends corners) and is conforming across them; the Gmsh writer writes
          one 2D physical group per region and one 1D group per interface. "(none)" (default):
          the cells' union is one domain.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="MergeScore"
                         label="Merge Score"
                         command="SetMergeScore"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Metric"/>
          <Entry value="1" text="Paper (Omega)"/>
        </EnumerationDomain>
        <Documentation>
          How triangle pairs are ranked for merging: Metric (default) scores a quad by its
          squareness and its alignment in metric space; Paper is the direction score Omega of the
          paper (its equations 10 and 11).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AugmentDepth"
                         label="Augment Depth"
                         command="SetAugmentDepth"
                         number_of_elements="1"
                         default_values="6">
        <IntRangeDomain name="range" min="0" max="20"/>
        <Documentation>
          Longest augmenting path, in candidate edges, that re-pairs leftover triangles after the
          greedy merging, each path taken only when the quads it makes score better than those it
          breaks, less a bonus for the two triangles it merges: fewer irregular vertices and more
          edges in the metric band. Default 6; 0: the greedy matching alone.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ValenceCost"
                            label="Valence Cost"
                            command="SetValenceCost"
                            number_of_elements="1"
                            default_values="0.3">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>
          Topological clean-up after the merging: a leftover triangle moves across a neighbouring
          quad when the new quad scores at least 0.25 and the score gained, plus this cost for
          each irregular node removed (less for each made), is positive. Fewer irregular
          vertices. Default 0.3, meant for the metric merge score; 0 turns it off.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RecutTriangles"
                         label="Recut Triangles"
                         command="SetRecutTriangles"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Last clean-up of the merging: two leftover triangles and up to three quads between them
          are cut again into quads when that removes at least three irregular vertices of the
          final mesh (the triangles' centres and at least one irregular node). Default on.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RepairDefects"
                         label="Repair Defects"
                         command="SetRepairDefects"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          After the merging: around each interior node in other than four elements or in a
          leftover triangle, the elements are made again with the node deleted or moved by 0.3 of
          its cell; an edit is kept when it removes irregular vertices of the final mesh and keeps
          the quality, the edge lengths and the alignment around it. Meshes of more than 10,000
          free nodes are left as they are. Default on.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AlignmentSweeps"
                         label="Alignment Sweeps"
                         command="SetAlignmentSweeps"
                         number_of_elements="1"
                         default_values="5">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          All-quad mode: sweeps that move nodes (boundary nodes along the boundary) so that the
          edges follow the metric's axes. Default 5; 0 turns them off.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SmoothingIterations"
                         label="Smoothing Iterations"
                         command="SetSmoothingIterations"
                         number_of_elements="1"
                         default_values="4">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          All-quad mode: smoothing sweeps, each move accepted only when it raises the worst metric
          scaled Jacobian of the node's quads. Default 4; 0 turns them off.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SlideBoundary"
                         label="Slide Boundary"
                         command="SetSlideBoundary"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Let the alignment and the smoothing move boundary nodes along the input boundary (the
          corners stay where they are).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RepairEdgeLengths"
                         label="Repair Edge Lengths"
                         command="SetRepairEdgeLengths"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          After the smoothing, move nodes with an edge outside the metric band [1/sqrt 2, sqrt 2]
          to bring their edges into it, never taking a quad's metric scaled Jacobian below 0.75
          (unless it was lower) nor an aligned edge more than 3 degrees off its axis.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RepairAlignment"
                         label="Repair Alignment"
                         command="SetRepairAlignment"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          After the global alignment solve (with smoothing), a repair of the alignment's 90th
          percentile: each interior node with an edge more than 10 degrees off the metric's axes
          moves while that brings more of its edges within 10 degrees. An edge within the
          percentile at the start goes no further off than it was (or than 10 degrees); one beyond
          it may. No edge leaves 3 degrees or the metric band; quads keep a metric scaled Jacobian
          of min(0.6, their worst before). Turn it off for error-driven adaptation from a
          Hessian: it raises the largest interpolation error there (up to 24% on the bundled
          front).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RotatePoorQuads"
                         label="Rotate Poor Quads"
                         command="SetRotatePoorQuads"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          After the smoothing (none without it), each strictly convex quad whose metric scaled
          Jacobian is below 0.3 tries the two other cuts of the hexagon it makes with a neighbour
          (an edge rotation), made when both new quads are strictly convex and the worse of the
          two rises by more than 0.05; the interior nodes around then move to raise their worst
          quad. Boundary nodes stay where they are.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GlobalAlignment"
                         label="Global Alignment"
                         command="SetGlobalAlignment"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Very last, one global least-squares solve aligns the edges with the metric's axes (the
          misfit goes to few edges near the lattice's defects), never taking a quad's metric
          scaled Jacobian below 0.5 (unless it was lower) nor an edge out of the metric band.
          On meshes with more interior free nodes than Global Alignment Max Nodes it moves a
          window of at most that many, where the 90th percentile of the edges' angles is past 5
          degrees (Global Alignment Window Rings).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AlignmentPolish"
                         label="Alignment Polish"
                         command="SetAlignmentPolish"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          After the global alignment solve, when the 90th percentile of the edges' angles to the
          metric's axes is still past 10 degrees: a plain least-squares solve spreads the misfit
          left on few edges, kept only if it lowers that percentile and the share of edges more
          than 10 degrees off, the median staying within 2 degrees and the worst metric scaled
          Jacobian within 0.01 of its value before (or at least 0.5).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GlobalAlignmentMaxNodes"
                         label="Global Alignment Max Nodes"
                         command="SetGlobalAlignmentMaxNodes"
                         number_of_elements="1"
                         default_values="30000"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          The global alignment solve's largest count of free nodes: on larger meshes it moves a
          window of that many (Global Alignment Window Rings). Its cost grows faster than the
          node count: the cylinder case at sizes x0.25 (83,035 quads) took 59 s with all of them
          and 7 s without the solve.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GlobalAlignmentWindowRings"
                         label="Global Alignment Window Rings"
                         command="SetGlobalAlignmentWindowRings"
                         number_of_elements="1"
                         default_values="6"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          On meshes with more interior free nodes than Global Alignment Max Nodes, where the 90th
          percentile of the edges' angles to the metric's axes is past 5 degrees, the global
          alignment solve moves a window of at most that many: the nodes with an edge more than 5
          degrees off, the worst first, and their neighbours up to this many rings out. 0: no
          window, such meshes skip the solve.
        </Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Conversion">
        <Property name="MergeScore"/>
        <Property name="AugmentDepth"/>
        <Property name="ValenceCost"/>
        <Property name="RecutTriangles"/>
        <Property name="RepairDefects"/>
        <Property name="AlignmentSweeps"/>
        <Property name="SmoothingIterations"/>
        <Property name="SlideBoundary"/>
        <Property name="RepairEdgeLengths"/>
        <Property name="RepairAlignment"/>
        <Property name="RotatePoorQuads"/>
        <Property name="GlobalAlignment"/>
        <Property name="AlignmentPolish"/>
        <Property name="GlobalAlignmentMaxNodes"/>
        <Property name="GlobalAlignmentWindowRings"/>
      </PropertyGroup>
      <PropertyGroup label="Output">
        <Property name="OutputMode"/>
        <Property name="OutputCellType"/>
      </PropertyGroup>
      <PropertyGroup label="Regions">
        <Property name="RegionArray"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Anisotropic Quad Meshing"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="QuadMeshQuality"
                 class="vtkQuadMeshQuality"
                 label="Quad Mesh Quality">
      <Documentation
        short_help="Quality of a 2D mesh against a metric tensor array."
        long_help="Measures any quad or triangle mesh against a metric tensor point array, the same way whoever made it.">
        Adds per-cell arrays (metric and physical scaled Jacobians, worst metric edge-length ratio,
        worst alignment) and a field-data summary "MeshQuality": the share of edges whose metric
        length is in [1/sqrt(2), sqrt(2)], the scaled Jacobians, the alignment median and 90th
        percentile (over the edges where the metric has axes; IsotropicEdges is the share of the
        others, and a cell with only such edges has no alignment, NaN), the shares of edges more
        than 10 degrees off (EdgesOff10Degrees; the 90th percentile is within 10 degrees when it
        is at most 0.1) and of boundary edges so (BoundaryEdgesOff10Degrees: they follow the input
        boundary), the element count over the metric area and the share of irregular interior
        vertices; and "MeshValidity".
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_tensor" attribute_type="point" number_of_components="6,9"/>
      </InputProperty>
      <StringVectorProperty name="TensorArray"
                            label="Tensor Array"
                            command="SetTensorArray"
                            number_of_elements="1"
                            default_values="Metric">
        <ArrayListDomain name="array_list" attribute_type="Tensors" input_domain_name="input_tensor">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The point tensor array (9 or 6 components), in the project's convention: M = sum_i e_i
          e_i^T / h_i^2 with h_i the wanted edge lengths.
        </Documentation>
      </StringVectorProperty>
      <PropertyGroup label="Metric">
        <Property name="TensorArray"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Anisotropic Quad Meshing"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
