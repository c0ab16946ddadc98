<ServerManagerConfiguration>
  <ProxyGroup name="views">
    <!-- The Fiber Histogram View: the joint histogram of the active Fiber Surface display with
         its polygons, edited with the mouse, in the layout (its chart is the client's Qt widget,
         pqFiberHistogramView; nothing renders on the servers). -->
    <ViewProxy name="FiberHistogramView" class="vtkFiberHistogramView"
               label="Fiber Histogram View"
               processes="client|renderserver|dataserver"
               base_proxygroup="internal_views" base_proxyname="ViewBase">
      <Documentation>The joint histogram of the active source's Fiber Surface display, with
        its control polygons, to edit them in a view of the layout (as in the Fiber Polygons
        panel, linked both ways with the display).</Documentation>
    </ViewProxy>
  </ProxyGroup>

  <ProxyGroup name="misc">
    <!-- What a Fiber Surface display draws, read where its data is (information properties of
         the display itself are read from the client's object, which in client-server mode
         holds no data). The panel and the pvpython helpers use it. -->
    <Proxy name="FiberSurfacePublished" class="vtkFiberSurfacePublished" processes="dataserver">
      <ProxyProperty name="Representation" command="SetRepresentation">
        <Documentation>The display (a representation proxy shown as Fiber Surface).</Documentation>
      </ProxyProperty>
      <StringVectorProperty name="FiberArray1Drawn" command="GetResolvedFiberArray1"
        information_only="1" number_of_elements="1"/>
      <StringVectorProperty name="FiberArray2Drawn" command="GetResolvedFiberArray2"
        information_only="1" number_of_elements="1"/>
      <DoubleVectorProperty name="FiberRanges" command="GetFiberRanges"
        information_only="1" number_of_elements="4" default_values="0 1 0 1"/>
      <DoubleVectorProperty name="FiberDefaultPolygon" command="GetFiberDefaultPolygon"
        information_only="1" number_of_elements="12" default_values="0 0 0 0 0 0 0 0 0 0 0 0"/>
      <DoubleVectorProperty name="FiberNoDataCounts" command="GetFiberNoDataCounts"
        information_only="1" number_of_elements="2" default_values="0 0"/>
    </Proxy>
  </ProxyGroup>

  <ProxyGroup name="representations">
    <!-- The "Fiber Surface" representation of image data (DESIGN.md section 3). It is a
         UniformGridVolumeRepresentation (all its volume properties stay available) whose
         mapper draws fiber surfaces of two point arrays. -->
    <RepresentationProxy name="FiberSurfaceRepresentation"
                         class="vtkFiberSurfaceRepresentation"
                         processes="client|renderserver|dataserver"
                         si_class="vtkSIProxy"
                         base_proxygroup="representations"
                         base_proxyname="UniformGridVolumeRepresentation">
      <Documentation short_help="Fiber surfaces of two point arrays of image data.">
        Renders, for each control polygon in the range of (FiberArray1, FiberArray2), the
        surface of points whose pair of values lies on the polygon's boundary, by GPU ray
        casting. All values are in data units of the two fields.
      </Documentation>

      <StringVectorProperty name="FiberArray1" label="Fiber Array 1" command="SetFiberArray1"
        number_of_elements="5" element_types="0 0 0 0 2"
        default_values_delimiter=";" default_values="0;0;0;0;">
        <FiberArrayListDomain name="array_list" attribute_type="Scalars" fiber_array="1">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </FiberArrayListDomain>
        <Documentation>First field: a single-component point array. By default f1, else the
          first single-component point array.</Documentation>
      </StringVectorProperty>

      <StringVectorProperty name="FiberArray2" label="Fiber Array 2" command="SetFiberArray2"
        number_of_elements="5" element_types="0 0 0 0 2"
        default_values_delimiter=";" default_values="1;0;0;0;">
        <FiberArrayListDomain name="array_list" attribute_type="Scalars" fiber_array="2">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
            <Property name="FiberArray1" function="FirstArray"/>
          </RequiredProperties>
        </FiberArrayListDomain>
        <Documentation>Second field: a single-component point array. By default f2, else the
          first single-component point array other than FiberArray1. The same array as
          FiberArray1 is drawn as chosen (its isosurfaces), with a warning.</Documentation>
      </StringVectorProperty>

      <!-- One number per command, so that the representation sees the list as it was set
           and reports a length that is not a multiple of 3 (three per command would drop the
           rest silently). -->
      <DoubleVectorProperty name="FiberPolygons" label="Fiber Polygons"
        command="AddFiberPolygonValue" clean_command="ClearFiberPolygons"
        repeat_command="1" number_of_elements_per_command="1"
        number_of_elements="0">
        <Documentation>Control polygons as flat (polygon index, value1, value2) triplets,
          vertices in order, polygon indices non-decreasing. Empty: one box around the densest
          region of the two fields' joint histogram.</Documentation>
      </DoubleVectorProperty>

      <!-- What is drawn. ParaView reads these from this process's object: in builtin and MPI
           sessions that is what is drawn; in client-server mode the client's object holds no
           data, so the panel and pvpython read them through the data-server proxy
           misc/FiberSurfacePublished (fibersurfaces.get_arrays, get_ranges, ...). -->
      <StringVectorProperty name="FiberArray1Drawn" command="GetResolvedFiberArray1"
        information_only="1" number_of_elements="1" panel_visibility="never">
        <Documentation>The first field drawn (FiberArray1, or the array chosen for
          it).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="FiberArray2Drawn" command="GetResolvedFiberArray2"
        information_only="1" number_of_elements="1" panel_visibility="never">
        <Documentation>The second field drawn.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="FiberRanges" command="GetFiberRanges"
        information_only="1" number_of_elements="4" default_values="0 1 0 1" panel_visibility="never">
        <Documentation>The finite ranges of the two fields over the whole dataset (all blocks
          and ranks): min1, max1, min2, max2.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FiberDefaultPolygon" command="GetFiberDefaultPolygon"
        information_only="1" number_of_elements="12"
        default_values="0 0 0 0 0 0 0 0 0 0 0 0" panel_visibility="never">
        <Documentation>The polygon drawn while FiberPolygons is empty, as (polygon index,
          value1, value2) triplets: a box around the densest region of the joint
          histogram.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FiberNoDataCounts" command="GetFiberNoDataCounts"
        information_only="1" number_of_elements="2" default_values="0 0" panel_visibility="never">
        <Documentation>The points without data (NaN or infinite) of the two fields over the
          whole dataset, each point counted once however it is split over ranks.</Documentation>
      </DoubleVectorProperty>

      <StringVectorProperty name="FiberPolygonsProblems" command="GetFiberPolygonsProblems"
        information_only="1" number_of_elements="1" panel_visibility="never">
        <Documentation>What is wrong with FiberPolygons, FiberPolygonColors and
          FiberPolygonClosed as set now (empty: nothing), one sentence per line.</Documentation>
      </StringVectorProperty>

      <DoubleVectorProperty name="FiberPolygonColors" label="Fiber Polygon Colors"
        command="AddFiberPolygonColorValue" clean_command="ClearFiberPolygonColors"
        repeat_command="1" number_of_elements_per_command="1"
        number_of_elements="0">
        <Documentation>RGBA per polygon (alpha below 1: translucent). Polygons without a
          colour get a default one.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="FiberPolygonClosed" label="Fiber Polygon Closed"
        command="AddFiberPolygonClosed" clean_command="ClearFiberPolygonClosed"
        repeat_command="1" number_of_elements_per_command="1"
        number_of_elements="0">
        <Documentation>1 (closed polygon) or 0 (open polyline) per polygon; missing
          entries are closed.</Documentation>
      </IntVectorProperty>

      <!-- The display's Opacity (shared with the other representations of the display). -->
      <DoubleVectorProperty name="Opacity" command="SetOpacity" number_of_elements="1"
        default_values="1.0">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Scales every polygon's alpha: 1 draws the polygons' own opacities, less
          makes every fiber surface translucent.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="FiberSegmentSize" label="Fiber Segment Size"
        command="SetFiberSegmentSize" number_of_elements="1" default_values="0.25">
        <DoubleRangeDomain name="range" min="0.001" max="64"/>
        <Documentation>March segment in voxels, from 0.001 to 64 (values outside are clamped,
          with a warning).</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="FiberMacrocellSize" label="Fiber Macrocell Size"
        command="SetFiberMacrocellSize" number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Documentation>Voxels per macrocell edge (empty-space skipping), from 1 to 64 (values
          outside are clamped, with a warning).</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="FiberInterpolation" label="Fiber Interpolation"
        command="SetFiberInterpolation" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Linear"/>
          <Entry value="1" text="Cubic B-Spline"/>
        </EnumerationDomain>
        <Documentation>Reconstruction filter of the two fields.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="FiberGuaranteedHits" label="Fiber Guaranteed Hits"
        command="SetFiberGuaranteedHits" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Step by range-space sphere tracing instead of fixed segments, so that
          no crossing thicker than the minimum step is missed.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="FiberBackend" label="Fiber Backend"
        command="SetFiberBackend" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Auto"/>
          <Entry value="1" text="GPU"/>
          <Entry value="2" text="CPU"/>
        </EnumerationDomain>
        <Documentation>Where the fiber surfaces are ray cast. GPU: the GLSL in VTK's volume
          ray caster. CPU: a multi-threaded C++ ray caster of the same frame, drawn into the
          view with its depth; much faster where OpenGL is a software rasteriser (pvserver
          nodes without GPUs, llvmpipe, OSMesa). Auto: the CPU on a software rasteriser, the
          GPU otherwise.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="FiberInterpolateBetweenHits" label="Fiber Interpolate Between Hits"
        command="SetFiberInterpolateBetweenHits" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>CPU backend, still frames with fixed steps: ray cast every fourth pixel
          in each direction first and fill the pixels between them with their mean where they hit
          the same polygon opaquely, close together and alike in colour. About twice as fast
          where a surface fills a large view; not the exact frame (a feature narrower than two
          pixels can be missed).</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="FiberInteractiveSubsampling" label="Fiber Interactive Subsampling"
        command="SetFiberInteractiveSubsampling" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>While the view is being interacted with, ray cast at a reduced image
          resolution (chosen so that a frame fits the interactive update rate) and write the
          depth of every pixel, so that the surfaces keep occluding geometry; still renders are
          full resolution.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="FiberInteractiveFrameTime" label="Fiber Interactive Frame Time"
        command="SetFiberInteractiveFrameTime" number_of_elements="1" default_values="0.04">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>The longest an interactive frame of the fiber surfaces should take, in
          seconds (0.04: 25 frames per second): the reduced resolution is chosen so that the
          frame fits this or the view's interactive frame time, whichever is shorter. 0 follows
          the view's time alone.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="FiberMergeBlocks" label="Fiber Merge Blocks"
        command="SetFiberMergeBlocks" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Composite input whose image blocks are pieces of one volume (the same
          grid, covering a box point for point, e.g. Extract Subset halves that share a plane)
          is drawn as that volume, so that nothing is lost or doubled where the blocks meet;
          this copies the arrays the surfaces read once. Off: block by block.</Documentation>
      </IntVectorProperty>
    </RepresentationProxy>

    <Extension name="UniformGridRepresentation">
      <RepresentationType subproxy="FiberSurfaceRepresentation" text="Fiber Surface"/>
      <SubProxy>
        <Proxy name="FiberSurfaceRepresentation" proxygroup="representations"
               proxyname="FiberSurfaceRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
        </ShareProperties>
        <ExposedProperties>
          <Property name="FiberPolygonsProblems"/>
          <Property name="FiberArray1Drawn"/>
          <Property name="FiberArray2Drawn"/>
          <Property name="FiberRanges"/>
          <Property name="FiberDefaultPolygon"/>
          <PropertyGroup label="Fiber Surfaces">
            <Property name="FiberArray1"/>
            <Property name="FiberArray2"/>
            <Property name="FiberSegmentSize"/>
            <Property name="FiberMacrocellSize"/>
            <Property name="FiberInterpolation"/>
            <Property name="FiberGuaranteedHits" panel_visibility="advanced"/>
            <Property name="FiberInteractiveSubsampling" panel_visibility="advanced"/>
            <Property name="FiberInteractiveFrameTime" panel_visibility="advanced"/>
            <Property name="FiberInterpolateBetweenHits" panel_visibility="advanced"/>
            <Property name="FiberBackend" panel_visibility="advanced"/>
            <Property name="FiberMergeBlocks" panel_visibility="advanced"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Fiber Surface"/>
            </Hints>
          </PropertyGroup>
          <!-- The polygon editor (pqFiberPolygonEditorWidget, in the GUI plugin build): a group
               panel_widget replaces the default widgets of every property in its group, so the
               three polygon properties have a group of their own. -->
          <PropertyGroup label="Fiber Polygons" panel_widget="fiber_polygon_editor">
            <Property name="FiberPolygons" function="FiberPolygons"/>
            <Property name="FiberPolygonColors" function="FiberPolygonColors"/>
            <Property name="FiberPolygonClosed" function="FiberPolygonClosed"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Fiber Surface"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
