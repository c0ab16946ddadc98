// Fiber surfaces: uniforms, in place of the custom-uniforms declarations of the volume ray caster's
// fragment shader; vtkFiberSurfaceVolumeMapper sets their values through the volume's
// fragment custom uniforms (which would otherwise declare samplers as int).
uniform sampler2D fiber_sdf;          // RGBA32F, one signed distance field per polygon
uniform sampler3D fiber_macrocells;   // RGBA32F, (min1, max1, min2, max2) per macrocell
uniform sampler3D fiber_macrocellSpeed; // R32F, bound on |du/ds| per macrocell (range/voxel)
uniform int fiber_guaranteed;         // 1: range-space sphere tracing, no missed crossings
uniform float fiber_minimumStep;      // voxels, the floor of a guaranteed step
uniform vec3 fiber_dims;              // point dimensions of the volume
uniform vec3 fiber_macrocellCount;    // macrocells per axis
uniform float fiber_macrocellSize;    // voxels per macrocell edge
uniform float fiber_segment;          // march segment in voxels
uniform int fiber_refineSteps;        // secant/bisection iterations per bracket
uniform int fiber_skipEmpty;          // 1: skip macrocells no boundary can cross
uniform int fiber_polygonCount;
uniform vec4 fiber_closed;            // per polygon: 1 closed, 0 open polyline
uniform vec4 fiber_colors[4];         // per polygon RGBA (A < 1: translucent)
uniform int fiber_exact;              // 1: exact distances from the vertices, 0: SDF texture
uniform vec2 fiber_vertices[256];     // polygon vertices, normalised range space
uniform int fiber_vertexStart[4];
uniform int fiber_vertexCount[4];
uniform float fiber_sdfResolution;
uniform vec4 fiber_material;          // ambient, diffuse, specular, specular power
uniform int fiber_lightCount;         // the renderer's lights that are on (0: a headlight)
uniform vec3 fiber_lightDirection[4]; // towards each light, dataset space
uniform vec3 fiber_lightColor[4];     // diffuse colour times intensity
