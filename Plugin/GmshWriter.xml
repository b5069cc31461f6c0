<ServerManagerConfiguration>
  <ProxyGroup name="writers">
    <!-- File > Save Data offers "Gmsh MSH 4.1 (*.msh)" for datasets (not composite data) whose
         cells are quads and triangles (or second-order quads), e.g. the mesh port of Anisotropic
         Quad Mesher. Python:
         SaveData("out.msh", proxy=mesh), or GmshMeshWriter(Input=mesh, FileName="out.msh"). -->
    <WriterProxy name="GmshMeshWriter"
                 class="vtkGmshMeshWriter"
                 label="Gmsh MSH 4.1 Writer">
      <Documentation
        short_help="Write a planar quad/triangle mesh as a Gmsh MSH 4.1 ASCII file."
        long_help="Writes the mesh as Gmsh MSH 4.1 ASCII, with a physical group per boundary loop and per boundary curve, for deal.II, FEniCS/dolfinx, MFEM and Gmsh.">
        Writes the points and the cells (VTK_QUAD, VTK_TRIANGLE, VTK_POLYGON of 3 or 4 points,
        counter-clockwise in the xy plane; or second-order quads of one kind, 8 or 9 nodes, with
        3-node boundary lines) as Gmsh MSH 4.1 ASCII. The 2D physical group 1
        "domain" holds every cell; each boundary loop is a 1D physical group of line elements,
        tag k "boundary_k": boundary_1 the largest loop (the outer boundary), then the holes.
        With a "BoundaryCurve" point array (the Anisotropic Quad Mesher's), each boundary curve c
        (the edges leaving the points where it is c) is also the 1D physical group "curve_c".
        With a "Region" cell array (the mesher's Region Array), each region L is the 2D group
        "region_L" instead of "domain", and the edges between two regions' cells are the 1D
        groups "interface_A_B".
        Node tag i + 1 is point i, element tag c + 1 is cell c. No other point or cell data is
        written. Other cell types, clockwise cells or a non-manifold boundary are an error and
        leave no file.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Documentation>
          The mesh: a dataset of quads and triangles (or second-order quads) in the xy plane.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName"
                            command="SetFileName"
                            number_of_elements="1">
        <Documentation>
          The file to write (*.msh).
        </Documentation>
      </StringVectorProperty>
      <Hints>
        <Property name="Input" show="0"/>
        <Property name="FileName" show="0"/>
        <WriterFactory extensions="msh" file_description="Gmsh MSH 4.1"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
