<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- Python name: MetricFromHessian. -->
    <SourceProxy name="MetricFromHessian"
                 class="vtkHessianMetric"
                 label="Metric From Hessian">
      <Documentation
        short_help="Builds the metric tensor array from a solution's Hessian, for mesh adaptation."
        long_help="Builds the 9-component metric tensor point array the meshers read from the Hessian of a solution (one or more fields) on the mesh it was computed on: the metric optimal for its linear interpolation error in the L^p norm, with about the number of elements asked.">
        The step between a coarse solve and the mesh of the next: the input is the mesh a solution
        was computed on (2D cells in the XY plane) with the solution as point arrays, each
        component of each array checked a field. At each point the Hessian H of a field is the least-squares fit of a quadratic to the
        values at its neighbours (exact for quadratic fields, boundary points included). The
        metric is the one optimal for the linear interpolation error in the L^p norm (Loseille
        and Alauzet): M = D (det |H|)^(-1/(2p+2)) |H|, with the aspect ratio bounded, the sizes
        bounded, a size gradation, and D such that the integral of sqrt(det M), about the number
        of quads the Anisotropic Quad Mesher makes, is the number of elements asked. With several
        fields, their |H|, each relative to its field's range, are intersected first. Adds the
        point arrays "Metric" (the active tensors: the Anisotropic Quad Mesher in Tensor mode on
        this output meshes the same domain again), "MetricEllipse" (for Tensor Glyph, as Metric
        Tensor) and "Hessian" (the first field's), and a JSON summary "HessianMetric" in field
        data. Errors (no array checked and no active scalars, a value that is not finite, no 2D
        cell, points off the XY plane) give an empty output; linear fields (their Hessians
        vanish) are left out with a warning, constant ones (varying by at most 1,000 units of
        their type's rounding, such as a 2D velocity's z component) silently (all left out: a
        uniform metric), and bounds that keep the element count from the number asked give a
        warning.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_point" attribute_type="point"/>
        <Documentation>
          The mesh the solution was computed on (2D cells in the XY plane), with the solution as
          point arrays.
        </Documentation>
      </InputProperty>

      <StringVectorProperty name="SolutionArrays"
                            label="Solution Arrays"
                            command="AddSolutionArray"
                            clean_command="ClearSolutionArrays"
                            repeat_command="1"
                            number_of_elements_per_command="1">
        <ArrayListDomain name="array_list" attribute_type="Scalars"
                         input_domain_name="input_point">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Hints>
          <!-- No run-time default (it would check every array, a metric tensor too): none
               checked means the active point scalars. -->
          <NoDefault/>
        </Hints>
        <Documentation>
          The point arrays of the solution whose interpolation error the metric bounds. Each
          component of each array checked is a field (a velocity's components, a pressure); with
          several, each field's Hessian is taken relative to its range and the metric refines for
          all of them (their intersection), still with Target Elements in all. None checked:
          the input's active point scalars.
        </Documentation>
      </StringVectorProperty>

      <StringVectorProperty name="SolutionArray"
                            label="Solution Array"
                            command="SetSolutionArray"
                            number_of_elements="1"
                            default_values=""
                            panel_visibility="never">
        <Documentation>
          One solution array, taken before those of Solution Arrays: the single-array property of
          earlier versions, kept for their scripts (SolutionArray="u"); hidden in the panel.
        </Documentation>
      </StringVectorProperty>

      <DoubleVectorProperty name="TargetElements"
                            label="Target Elements"
                            command="SetTargetElements"
                            number_of_elements="1"
                            default_values="2000">
        <DoubleRangeDomain name="range" min="1" max="1e9"/>
        <Documentation>
          The number of elements asked: the metric's complexity, the integral of sqrt(det M) over
          the domain, which is about the number of quads the Anisotropic Quad Mesher makes.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="ErrorNorm"
                            label="Error Norm p"
                            command="SetErrorNorm"
                            number_of_elements="1"
                            default_values="2">
        <DoubleRangeDomain name="range" min="0" max="1e6"/>
        <Documentation>
          The p of the L^p norm of the interpolation error the metric is optimal for, at least 1;
          0 means infinity. Smaller p refines weak features too, larger p the strongest only.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MinimumSize"
                            label="Minimum Size"
                            command="SetMinimumSize"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          The smallest element size; 0 means 1e-5 of the bounding-box diagonal.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MaximumSize"
                            label="Maximum Size"
                            command="SetMaximumSize"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          The largest element size; 0 means a quarter of the bounding-box diagonal.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MaximumAspectRatio"
                            label="Maximum Aspect Ratio"
                            command="SetMaximumAspectRatio"
                            number_of_elements="1"
                            default_values="100">
        <DoubleRangeDomain name="range" min="1" max="1e6"/>
        <Documentation>
          The largest aspect ratio of the metric (long size over short size).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Gradation"
                            label="Gradation"
                            command="SetGradation"
                            number_of_elements="1"
                            default_values="1.3">
        <DoubleRangeDomain name="range" min="1" max="1e6"/>
        <Documentation>
          Size gradation: along the input's cell edges, sizes grow by at most about this factor
          per element, in every direction (1: none). On the bundled front, 1.3 against none:
          edges in the metric band 0.965 against 0.943, irregular vertices 7.1% against 8.2%,
          the same or a lower interpolation error (1% lower at 1,000 elements, 11% at 4,000);
          stronger gradations make better quads and a larger error.
        </Documentation>
      </DoubleVectorProperty>

      <StringVectorProperty name="OutputArrayName"
                            label="Output Array Name"
                            command="SetOutputArrayName"
                            number_of_elements="1"
                            default_values="Metric">
        <Documentation>
          Name of the metric tensor array (9 components) added to the point data.
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="EllipseArrayName"
                            label="Ellipse Array Name"
                            command="SetEllipseArrayName"
                            number_of_elements="1"
                            default_values="MetricEllipse">
        <Documentation>
          Name of the ellipse tensor array M^(-1/2) for Tensor Glyph (empty: not added).
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="HessianArrayName"
                            label="Hessian Array Name"
                            command="SetHessianArrayName"
                            number_of_elements="1"
                            default_values="Hessian">
        <Documentation>
          Name of the recovered Hessian array (9 components, the XY block; empty: not added).
        </Documentation>
      </StringVectorProperty>

      <PropertyGroup label="Solution">
        <Property name="SolutionArrays"/>
        <Property name="SolutionArray"/>
        <Property name="TargetElements"/>
        <Property name="ErrorNorm"/>
      </PropertyGroup>
      <PropertyGroup label="Bounds">
        <Property name="MinimumSize"/>
        <Property name="MaximumSize"/>
        <Property name="MaximumAspectRatio"/>
        <Property name="Gradation"/>
      </PropertyGroup>
      <PropertyGroup label="Output">
        <Property name="OutputArrayName"/>
        <Property name="EllipseArrayName"/>
        <Property name="HessianArrayName"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Anisotropic Quad Meshing"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
