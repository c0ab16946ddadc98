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

    // Fixed steps in a piece: a ray that lies in a plane shared with another piece (within
    // 1e-3 voxel of it where its line crosses the whole volume's slabs along the other two
    // axes, the same in every piece, and nearly parallel to it) neither enters nor leaves
    // either piece through that plane, so the sharing out of the grid's brackets
    // below does not split it, and both pieces' boxes hold it. It is moved into the plane and
    // drawn by the piece above it, whose half-open owned box [lo, hi) holds the plane; the
    // piece below leaves it. The pieces' rays differ by the rounding of VTK's per-piece entry
    // points, far less than the band, so both decide alike (FiberRayCaster's SetupRay does
    // the same).
    bool fiberOtherPiece = false;
    if (fiber_piece == 1 && fiber_guaranteed == 0)
    {
      for (int a = 0; a < 3; ++a)
      {
        float t0 = -1e30;
        float t1 = 1e30;
        for (int b = 0; b < 3; ++b)
        {
          if (b != a && abs(g_fiberDir[b]) > 1e-12)
          {
            float tb0 = (fiber_wholeLo[b] - g_fiberQ0[b]) / g_fiberDir[b];
            float tb1 = (fiber_wholeHi[b] - g_fiberQ0[b]) / g_fiberDir[b];
            t0 = max(t0, min(tb0, tb1));
            t1 = min(t1, max(tb0, tb1));
          }
        }
        float q0 = g_fiberQ0[a] + t0 * g_fiberDir[a];
        float q1 = g_fiberQ0[a] + t1 * g_fiberDir[a];
        bool inLow = fiber_ownedLo[a] != fiber_wholeLo[a] && abs(q0 - fiber_ownedLo[a]) <= 1e-3 &&
          abs(q1 - fiber_ownedLo[a]) <= 1e-3;
        bool inHigh = fiber_ownedHi[a] != fiber_wholeHi[a] && abs(q0 - fiber_ownedHi[a]) <= 1e-3 &&
          abs(q1 - fiber_ownedHi[a]) <= 1e-3;
        if ((inLow || inHigh) && abs(g_fiberDir[a]) <= 1e-3)
        {
          g_fiberQ0[a] = inLow ? fiber_ownedLo[a] : fiber_ownedHi[a];
          g_fiberDir[a] = 0.0;
          g_fiberDir = normalize(g_fiberDir);
          fiberOtherPiece = fiberOtherPiece || !inLow;
        }
      }
    }

    // Where the ray enters and leaves the points this volume owns (the grid [0, dims - 1],
    // less the ghost points around a piece of a split image) and where opaque geometry stops it.
    vec3 safeDir = vec3(abs(g_fiberDir.x) > 1e-12 ? g_fiberDir.x : 1e-12,
      abs(g_fiberDir.y) > 1e-12 ? g_fiberDir.y : 1e-12, abs(g_fiberDir.z) > 1e-12 ? g_fiberDir.z : 1e-12);
    // Guaranteed steps in a piece march up to one point into the ghost points across the
    // faces shared with other pieces (the B-spline reads 1 point below and 2 above a sample)
    // and keep the hits in the half-open owned box: each crossing is found once, by the piece
    // that holds it, with the steps around it one continuous march (FiberRayCaster's
    // Frame::MarchLo).
    g_fiberOwnHits = fiber_piece == 1 && fiber_guaranteed == 1;
    bvec3 lowFaces = g_fiberOwnHits ? notEqual(fiber_ownedLo, fiber_wholeLo) : bvec3(false);
    bvec3 highFaces = g_fiberOwnHits ? notEqual(fiber_ownedHi, fiber_wholeHi) : bvec3(false);
    vec3 lowShared = vec3(lowFaces);
    vec3 highShared = vec3(highFaces);
#if FIBER_BSPLINE
    vec3 stencilBelow = vec3(1.0);
    vec3 stencilAbove = vec3(2.0);
#else
    vec3 stencilBelow = vec3(0.0);
    vec3 stencilAbove = vec3(0.0);
#endif
    vec3 marchLo = fiber_ownedLo - lowShared * clamp(fiber_ownedLo - stencilBelow, 0.0, 1.0);
    vec3 marchHi = fiber_ownedHi +
      highShared * clamp(fiber_dims - vec3(1.0) - fiber_ownedHi - stencilAbove, 0.0, 1.0);
    // The border between two pieces' hits lies 1e-3 voxel below the shared plane where the
    // march reaches across it (FiberRayCaster's ShareOffset): off the lattice plane, where an
    // axis-aligned camera puts whole rows of rays, whose positions differ between pieces by
    // the rounding of VTK's per-piece entry points. (A selecting mix: the blending one
    // computes 1e30 + (23 - 1e30) = 0 in float.)
    vec3 offsetLo = mix(vec3(0.0), vec3(1e-3), greaterThan(fiber_ownedLo - marchLo, vec3(0.0)));
    vec3 offsetHi = mix(vec3(0.0), vec3(1e-3), greaterThan(marchHi - fiber_ownedHi, vec3(0.0)));
    g_fiberKeepLo = mix(vec3(-1e30), fiber_ownedLo - offsetLo, lowFaces);
    g_fiberKeepHi = mix(vec3(1e30), fiber_ownedHi - offsetHi, highFaces);
    vec3 ta = (marchLo - g_fiberQ0) / safeDir;
    vec3 tb = (marchHi - g_fiberQ0) / safeDir;
    vec3 tFar = max(ta, tb);
    vec3 tNear = min(ta, tb);
    float tStart = max(0.0, max(max(tNear.x, tNear.y), tNear.z));
    float tExit = min(min(tFar.x, tFar.y), tFar.z);
    vec3 qTerm = g_terminatePos * fiber_dims - vec3(0.5);
    float tTerm = dot(qTerm - g_fiberQ0, g_fiberDir);
    float tEnd = min(tExit, tTerm);

    g_fragColor = vec4(0.0);
    g_fiberCloseAtEnd = true;
    if (tEnd > tStart && fiber_polygonCount > 0 && !fiberOtherPiece)
    {
      // The sample loop stops at each bracket a boundary crosses; its crossings are located,
      // shaded and composited here, once, and the loop goes on behind translucent ones.
      // A piece of a split volume marches the whole volume's fixed-step grid, from where
      // the ray enters the whole box, so that pieces take the samples one process takes.
      // The grid starts where the ray enters the whole box, or at the camera's near plane
      // when that lies inside it (the camera in the volume), as FiberRayCaster::SetupRay does:
      // VTK's entry point is then its near plane moved forward a little, and a piece's entry
      // into the whole box lies behind the camera.
      float tNearPlane = fiberNearPlaneT(g_fiberQ0, g_fiberDir);
      float tGrid = min(tStart, max(max(max(tNear.x, tNear.y), tNear.z), tNearPlane));
      if (fiber_piece == 1)
      {
        vec3 wa = (fiber_wholeLo - g_fiberQ0) / safeDir;
        vec3 wb = (fiber_wholeHi - g_fiberQ0) / safeDir;
        vec3 wNear = min(wa, wb);
        tGrid = min(tStart, max(max(max(wNear.x, wNear.y), wNear.z), tNearPlane));
        if (fiber_guaranteed == 0)
        {
          // The whole volume's brackets are shared out by their end sample (FiberRayCaster's
          // OwnGridBrackets): through a face shared with the previous piece the ray starts at
          // the last grid sample before it, in the ghost points, rebased so that t stays
          // positive; through one shared with the next piece it leaves without a closing
          // sample (that bracket is the next piece's).
          vec3 entryPlane = mix(fiber_ownedHi, fiber_ownedLo, step(0.0, g_fiberDir));
          vec3 entryWhole = mix(fiber_wholeHi, fiber_wholeLo, step(0.0, g_fiberDir));
          vec3 exitPlane = mix(fiber_ownedLo, fiber_ownedHi, step(0.0, g_fiberDir));
          vec3 exitWhole = mix(fiber_wholeLo, fiber_wholeHi, step(0.0, g_fiberDir));
          float entryTol = 1e-5 * max(1.0, abs(tStart));
          float exitTol = 1e-5 * max(1.0, abs(tExit));
          bool interiorEntry = false;
          bvec3 interiorExitFaces = bvec3(false);
          for (int a = 0; a < 3; ++a)
          {
            interiorEntry = interiorEntry ||
              (abs(tNear[a] - tStart) <= entryTol && entryPlane[a] != entryWhole[a]);
            interiorExitFaces[a] = abs(tFar[a] - tExit) <= exitTol && exitPlane[a] != exitWhole[a];
          }
          if (any(interiorExitFaces) && tExit < tTerm)
          {
            // Only if the next piece's ghost points (as many as this piece has beyond the
            // face) reach back to the last grid sample before it.
            float tLast = tGrid + floor((tExit - tGrid) / fiber_segment) * fiber_segment;
            vec3 qLast = g_fiberQ0 + tLast * g_fiberDir;
            vec3 ghosts = mix(fiber_ownedLo, fiber_dims - vec3(1.0) - fiber_ownedHi, step(0.0, g_fiberDir));
            vec3 reach = abs(qLast - exitPlane);
            bool reached = false;
            for (int a = 0; a < 3; ++a)
            {
              reached = reached || (interiorExitFaces[a] && ghosts[a] > 0.0 && reach[a] <= ghosts[a]);
            }
            g_fiberCloseAtEnd = !reached;
          }
          if (interiorEntry)
          {
            float t = tGrid + floor((tStart - tGrid) / fiber_segment) * fiber_segment;
            vec3 q = g_fiberQ0 + t * g_fiberDir;
            if (t < tStart && all(greaterThanEqual(q, vec3(0.0))) &&
              all(lessThanEqual(q, fiber_dims - vec3(1.0))))
            {
              g_fiberQ0 = q;
              tEnd -= t;
              tGrid -= t;
              tStart = 0.0;
            }
          }
        }
      }
      fiberBeginRay(tStart, tEnd, tGrid);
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
