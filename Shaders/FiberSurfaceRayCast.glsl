  // Fiber surfaces: the whole ray cast, in place of the shading initialisation in castRay(), after the
  // mapper's own ray setup, cropping/clipping and depth-buffer termination, and ends the
  // mapper's sampling loop before it starts.
  {
    vec3 texStart = g_dataPos - g_rayJitter; // the mapper offsets the entry by one step
    g_fiberQ0 = texStart * fiber_dims - vec3(0.5);
    vec3 dirIndex = normalize(g_dirStep) * fiber_dims;
    g_fiberDir = normalize(dirIndex);
    g_fiberRayDirDs = computeRayDirection();
    fiberPolygonMasks();

    // Where the ray leaves the grid [0, dims - 1] and where opaque geometry stops it.
    vec3 safeDir = vec3(abs(g_fiberDir.x) > 1e-12 ? g_fiberDir.x : 1e-12,
      abs(g_fiberDir.y) > 1e-12 ? g_fiberDir.y : 1e-12, abs(g_fiberDir.z) > 1e-12 ? g_fiberDir.z : 1e-12);
    vec3 ta = (vec3(0.0) - g_fiberQ0) / safeDir;
    vec3 tb = (fiber_dims - vec3(1.0) - g_fiberQ0) / safeDir;
    vec3 tFar = max(ta, tb);
    vec3 tNear = min(ta, tb);
    float tStart = max(0.0, max(max(tNear.x, tNear.y), tNear.z));
    float tExit = min(min(tFar.x, tFar.y), tFar.z);
    vec3 qTerm = g_terminatePos * fiber_dims - vec3(0.5);
    float tTerm = dot(qTerm - g_fiberQ0, g_fiberDir);
    float tEnd = min(tExit, tTerm);

    g_fragColor = vec4(0.0);
    if (tEnd > tStart && fiber_polygonCount > 0)
    {
      // The sample loop stops at each bracket a boundary crosses; its crossings are located,
      // shaded and composited here, once, and the loop goes on behind translucent ones.
      fiberBeginRay(tStart, tEnd);
      for (int crossing = 0; crossing < FIBER_MAX_CROSSINGS && fiberFindCrossing(); ++crossing)
      {
        fiberResolveBracket();
        fiberAcceptSample();
        if (g_fiberDone)
        {
          break;
        }
      }
    }
    if (g_fiberFirstHit < 0.0)
    {
      discard;
    }
    // Depth: the first opaque hit, else the first translucent one.
    float tDepth = g_fiberOpaqueHit >= 0.0 ? g_fiberOpaqueHit : g_fiberFirstHit;
    g_fiberDepth = fiberWindowDepth(g_fiberQ0 + tDepth * g_fiberDir);
    g_exit = true; // nothing left for the mapper's own loop
  }
