// Fiber surfaces: uniforms, in place of the custom-uniforms declarations of the volume ray
// caster's fragment shader; vtkFiberSurfaceVolumeMapper sets their values through the
// volume's fragment custom uniforms (which would otherwise declare samplers as int).
//
// The mapper prepends, from its own C++ constants so that the two cannot drift:
//   FIBER_MAX_POLYGONS      vtkFiberSurfaceVolumeMapper::MaximumNumberOfPolygons (4: the SDF
//                           texture has one RGBA channel per polygon, distances are a vec4)
//   FIBER_MAX_VERTICES      vtkFiberSurfaceVolumeMapper::MaximumNumberOfExactVertices
//   FIBER_MAX_LIGHTS        vtkFiberSurfaceVolumeMapper::MaximumNumberOfLights
//   FIBER_BSPLINE, FIBER_MANUAL_TRILINEAR   the reconstruction filter (compiled in)
//   FIBER_OPEN_POLYLINES    1 when some drawn polygon is an open polyline (its chord test
//                           is compiled in only then)
//   FIBER_COLOR_BY          1 when the surfaces are coloured by a point array
#if FIBER_MAX_POLYGONS != 4
#error "fiber distances are packed one polygon per vec4 component"
#endif

// Loop caps. Each iteration of the sample loop takes at most one sample and steps at most
// one macrocell, so a ray needs about (samples + macrocells) iterations; GPUs never reach
// this cap (llvmpipe ends every shader invocation far earlier, after 65535 loop iterations
// of all loops together, see vtkFiberSurfaceVolumeMapper::LlvmpipeSampleBudget).
#define FIBER_MAX_MARCH_ITERATIONS 1000000
// Brackets with a crossing that one ray composites (translucent surfaces keep it going).
#define FIBER_MAX_CROSSINGS 100000

uniform sampler2D fiber_sdf;          // RGBA32F, one signed distance field per polygon
uniform sampler3D fiber_macrocells;   // RGBA32F, (min1, max1, min2, max2) per macrocell
uniform sampler3D fiber_macrocellSpeed; // R32F, bound on |du/ds| per macrocell (range/voxel)
uniform int fiber_guaranteed;         // 1: range-space sphere tracing, no missed crossings
uniform float fiber_minimumStep;      // voxels, the floor of a guaranteed step
uniform vec3 fiber_dims;              // point dimensions of the volume
uniform vec3 fiber_ownedLo;           // the points it owns (rays enter and leave there);
uniform vec3 fiber_ownedHi;           // ghost points beyond them are only sampled
uniform vec3 fiber_wholeLo;           // the whole volume the input is a piece of, in its
uniform vec3 fiber_wholeHi;           // index space
uniform int fiber_piece;              // 1: a piece (the whole box is not the owned box)
uniform vec3 fiber_macrocellCount;    // macrocells per axis
uniform float fiber_macrocellSize;    // voxels per macrocell edge
uniform float fiber_segment;          // march segment in voxels
uniform int fiber_refineSteps;        // secant/bisection iterations per bracket
uniform float fiber_refineTolerance;  // ... or fewer, once the bracket is this short (voxels)
uniform int fiber_skipEmpty;          // 1: skip macrocells no boundary can cross
uniform int fiber_polygonCount;
uniform vec4 fiber_closed;            // per polygon: 1 closed, 0 open polyline
uniform vec4 fiber_colors[FIBER_MAX_POLYGONS]; // per polygon RGBA (A < 1: translucent)
uniform int fiber_exact;              // bit p: polygon p takes exact distances from its vertices,
                                      // else its SDF texture channel alone (over the vertex budget)
uniform vec2 fiber_vertices[FIBER_MAX_VERTICES]; // polygon vertices, normalised range space
uniform int fiber_vertexStart[FIBER_MAX_POLYGONS];
uniform int fiber_vertexCount[FIBER_MAX_POLYGONS];
uniform float fiber_sdfResolution;
uniform vec4 fiber_material;          // ambient, diffuse, specular, specular power
uniform int fiber_lightCount;         // the renderer's lights that are on (0: a headlight)
uniform vec3 fiber_lightDirection[FIBER_MAX_LIGHTS]; // towards each light, dataset space
uniform vec3 fiber_lightColor[FIBER_MAX_LIGHTS];     // diffuse colour times intensity

#if FIBER_COLOR_BY
uniform sampler3D fiber_colorField;   // R32F, the colouring array's scalar per point
uniform sampler2D fiber_colorTable;   // RGBA32F, the lookup table sampled over its range
uniform vec2 fiber_colorRange;        // the table's range (log10 of it for a log scale)
uniform int fiber_colorLog;           // 1: log-scale table
uniform vec4 fiber_colorNan;          // the table's colour for NaN
#endif
