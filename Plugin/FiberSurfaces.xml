<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="FiberTestVolume" class="vtkFiberTestVolume" label="Fiber Test Volume">
      <Documentation short_help="Analytic bivariate volume with known fiber surfaces.">
        Samples an analytic pair of fields (f1, f2) on [-1, 1]^3: Prism, Revolution,
        Sphere-Plane, Molecular Orbital, Marschner-Lobb or Turbulence.
      </Documentation>
      <IntVectorProperty name="Preset" command="SetPreset" number_of_elements="1" default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Prism"/>
          <Entry value="1" text="Revolution"/>
          <Entry value="2" text="Sphere-Plane"/>
          <Entry value="3" text="Molecular Orbital"/>
          <Entry value="4" text="Marschner-Lobb"/>
          <Entry value="5" text="Turbulence"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <IntVectorProperty name="Dimensions" command="SetDimensions" number_of_elements="3" default_values="64 64 64">
        <IntRangeDomain name="range" min="1 1 1"/>
      </IntVectorProperty>
      <IntVectorProperty name="OutputScalarType" command="SetOutputScalarType" number_of_elements="1" default_values="10">
        <EnumerationDomain name="enum">
          <Entry value="10" text="float"/>
          <Entry value="11" text="double"/>
        </EnumerationDomain>
      </IntVectorProperty>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="FiberJointHistogram" class="vtkFiberJointHistogram" label="Fiber Joint Histogram">
      <Documentation short_help="Joint 2D histogram of two point arrays (log-scaled counts).">
        Bins two point arrays into a 2D histogram image in data units, with Count and
        LogCount arrays. NaN/inf samples are skipped.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkDataSet"/></DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"/>
      </InputProperty>
      <StringVectorProperty name="Array1" label="Array 1" command="SetInputArrayToProcess"
        number_of_elements="5" element_types="0 0 0 0 2" default_values_delimiter=";" default_values="0;0;0;0;">
        <FiberArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array" fiber_array="1">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </FiberArrayListDomain>
      </StringVectorProperty>
      <StringVectorProperty name="Array2" label="Array 2" command="SetInputArrayToProcess"
        number_of_elements="5" element_types="0 0 0 0 2" default_values_delimiter=";" default_values="1;0;0;0;">
        <FiberArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array" fiber_array="2">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
            <Property name="Array1" function="FirstArray"/>
          </RequiredProperties>
        </FiberArrayListDomain>
      </StringVectorProperty>
      <StringVectorProperty name="Array1Used" command="GetUsedArray1" information_only="1"
        number_of_elements="1" panel_visibility="never">
        <Documentation>The first array binned at the last update (Array 1, or the one chosen
          by the Fiber Surface representation's rule when none is named).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="Array2Used" command="GetUsedArray2" information_only="1"
        number_of_elements="1" panel_visibility="never">
        <Documentation>The second array binned at the last update.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="NumberOfBins" command="SetNumberOfBins" number_of_elements="2" default_values="256 256">
        <IntRangeDomain name="range" min="1 1" max="4096 4096"/>
      </IntVectorProperty>
      <IntVectorProperty name="LogScale" command="SetLogScale" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <!-- A custom (e.g. global) range, so that the histograms of several ranks share their
           bins and can be summed (the polygon editor panel passes the data information's). -->
      <IntVectorProperty name="UseCustomRanges" command="SetUseCustomRanges" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <DoubleVectorProperty name="Range1" command="SetRange1" number_of_elements="2"
        default_values="0 1" panel_visibility="advanced"/>
      <DoubleVectorProperty name="Range2" command="SetRange2" number_of_elements="2"
        default_values="0 1" panel_visibility="advanced"/>
      <!-- On here (off in C++): this proxy runs on every rank of the data server at every
           update, so the filter may gather the ranks' image block frames to count composite
           blocks that tile one volume once over the ranks (a collective). -->
      <IntVectorProperty name="GatherBlocksOverRanks" command="SetGatherBlocksOverRanks"
        number_of_elements="1" default_values="1" panel_visibility="never">
        <BooleanDomain name="bool"/>
        <Documentation>Decide over the image blocks of every MPI rank whether composite
          blocks are pieces of one volume, whose points are then counted once.</Documentation>
      </IntVectorProperty>
    </SourceProxy>

    <SourceProxy name="FiberRangeDistance" class="vtkFiberRangeDistance" label="Fiber Range Distance">
      <Documentation short_help="The range-space distance of two arrays to each control polygon.">
        Adds one array per polygon, FiberDistance0, FiberDistance1, ...: the distance of
        (Array 1, Array 2) to that polygon's boundary in the normalised range space the Fiber
        Surface representation uses (each field over its finite range on every block and
        rank), negative inside closed polygons, signed by the nearest segment's side for open
        polylines, NaN where a field has no value. Contour at 0 extracts the fiber surface;
        Threshold at or below 0 keeps the region inside a closed polygon. Any dataset, point
        or cell arrays, composite data.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
          <DataType value="vtkCompositeDataSet"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="any" number_of_components="1"/>
      </InputProperty>
      <StringVectorProperty name="FiberArray1" label="Fiber Array 1" command="SetInputArrayToProcess"
        number_of_elements="5" element_types="0 0 0 0 2" default_values_delimiter=";" default_values="0;0;0;0;">
        <FiberArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array" fiber_array="1">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </FiberArrayListDomain>
      </StringVectorProperty>
      <StringVectorProperty name="FiberArray2" label="Fiber Array 2" command="SetInputArrayToProcess"
        number_of_elements="5" element_types="0 0 0 0 2" default_values_delimiter=";" default_values="1;0;0;0;">
        <FiberArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array" fiber_array="2">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
            <Property name="FiberArray1" function="FirstArray"/>
          </RequiredProperties>
        </FiberArrayListDomain>
      </StringVectorProperty>
      <DoubleVectorProperty name="FiberPolygons" command="AddPolygonValue" clean_command="ClearPolygonValues"
        repeat_command="1" number_of_elements_per_command="1" number_of_elements="0">
        <Documentation>As the Fiber Surface representation's FiberPolygons: (polygon index,
          value1, value2) per vertex, in data units.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FiberPolygonClosed" command="AddPolygonClosed"
        clean_command="ClearPolygonClosed" repeat_command="1"
        number_of_elements_per_command="1" number_of_elements="0">
        <Documentation>1 (closed polygon) or 0 (open polyline) per polygon; missing: closed.</Documentation>
      </IntVectorProperty>
    </SourceProxy>

    <SourceProxy name="ExtractFiberSurface" class="vtkFiberSurfaceExtract" label="Extract Fiber Surface">
      <Documentation short_help="The fiber surfaces as a mesh, with areas and enclosed volumes.">
        The zero set of each polygon's Fiber Range Distance as triangles (flying edges on
        images), with a PolygonId cell array, normals and the two fields at the vertices; field
        data SurfaceArea per polygon and EnclosedVolume per closed polygon (the region where
        the distance is at most 0), summed over blocks and ranks. Any dataset, point or cell
        arrays, composite data.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
          <DataType value="vtkCompositeDataSet"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="any" number_of_components="1"/>
      </InputProperty>
      <StringVectorProperty name="FiberArray1" label="Fiber Array 1" command="SetInputArrayToProcess"
        number_of_elements="5" element_types="0 0 0 0 2" default_values_delimiter=";" default_values="0;0;0;0;">
        <FiberArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array" fiber_array="1">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </FiberArrayListDomain>
      </StringVectorProperty>
      <StringVectorProperty name="FiberArray2" label="Fiber Array 2" command="SetInputArrayToProcess"
        number_of_elements="5" element_types="0 0 0 0 2" default_values_delimiter=";" default_values="1;0;0;0;">
        <FiberArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array" fiber_array="2">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
            <Property name="FiberArray1" function="FirstArray"/>
          </RequiredProperties>
        </FiberArrayListDomain>
      </StringVectorProperty>
      <DoubleVectorProperty name="FiberPolygons" command="AddPolygonValue" clean_command="ClearPolygonValues"
        repeat_command="1" number_of_elements_per_command="1" number_of_elements="0">
        <Documentation>As the Fiber Surface representation's FiberPolygons.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FiberPolygonClosed" command="AddPolygonClosed"
        clean_command="ClearPolygonClosed" repeat_command="1"
        number_of_elements_per_command="1" number_of_elements="0"/>
      <IntVectorProperty name="ComputeVolumes" command="SetComputeVolumes" number_of_elements="1"
        default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Compute EnclosedVolume (one clip per closed polygon and block).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ExtractRegions" command="SetExtractRegions" number_of_elements="1"
        default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Also output the region inside each closed polygon (the cells where its
          distance is at most 0, with PolygonId) on the second output port.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Fiber Surfaces" index="0"/>
      <OutputPort name="Regions" index="1"/>
    </SourceProxy>

    <SourceProxy name="FiberHistogramChartImage" class="vtkFiberHistogramChartImage"
      label="Fiber Histogram Chart Image">
      <Documentation short_help="The polygon editor's chart (joint histogram and polygons) as an image.">
        Renders the Fiber Polygons panel's chart of a Fiber Joint Histogram (or of its counts
        alone, summed over the ranks) with the given polygons, off screen, into an RGB image.
        pvpython's fibersurfaces.save_histogram uses it.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData"/></DataTypeDomain>
      </InputProperty>
      <IntVectorProperty name="Size" command="SetSize" number_of_elements="2" default_values="400 400">
        <IntRangeDomain name="range" min="16 16" max="8192 8192"/>
      </IntVectorProperty>
      <StringVectorProperty name="FieldName1" command="SetFieldName1" number_of_elements="1" default_values="f1"/>
      <StringVectorProperty name="FieldName2" command="SetFieldName2" number_of_elements="1" default_values="f2"/>
      <DoubleVectorProperty name="FiberPolygons" command="AddPolygonValue" clean_command="ClearPolygonValues"
        repeat_command="1" number_of_elements_per_command="1" number_of_elements="0">
        <Documentation>As the Fiber Surface representation's FiberPolygons.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FiberPolygonColors" command="AddPolygonColorValue"
        clean_command="ClearPolygonColorValues" repeat_command="1"
        number_of_elements_per_command="1" number_of_elements="0"/>
      <IntVectorProperty name="FiberPolygonClosed" command="AddPolygonClosed"
        clean_command="ClearPolygonClosed" repeat_command="1"
        number_of_elements_per_command="1" number_of_elements="0"/>
    </SourceProxy>

    <SourceProxy name="FiberMacrocellGrid" class="vtkFiberMacrocellGrid" label="Fiber Macrocell Grid">
      <Documentation short_help="Min/max of two point arrays over n^3-voxel macrocells.">
        One cell per macrocell with MacrocellRange = (min1, max1, min2, max2), including the
        forward-neighbour voxels, as the fiber surface renderer uses for empty-space skipping.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData"/></DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"/>
      </InputProperty>
      <StringVectorProperty name="Array1" label="Array 1" command="SetInputArrayToProcess"
        number_of_elements="5" element_types="0 0 0 0 2" default_values_delimiter=";" default_values="0;0;0;0;">
        <FiberArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array" fiber_array="1">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </FiberArrayListDomain>
      </StringVectorProperty>
      <StringVectorProperty name="Array2" label="Array 2" command="SetInputArrayToProcess"
        number_of_elements="5" element_types="0 0 0 0 2" default_values_delimiter=";" default_values="1;0;0;0;">
        <FiberArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array" fiber_array="2">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
            <Property name="Array1" function="FirstArray"/>
          </RequiredProperties>
        </FiberArrayListDomain>
      </StringVectorProperty>
      <IntVectorProperty name="MacrocellSize" command="SetMacrocellSize" number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="1" max="64"/>
      </IntVectorProperty>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
