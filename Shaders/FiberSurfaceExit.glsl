  //VTK::Base::Exit
  // Fiber surfaces: the hit's depth, so polygonal geometry and fiber surfaces occlude each other.
  gl_FragDepth = g_fiberDepth;
