# Writes the scene of Sze, Liu & Lo (2004) test 3.4, the hemispherical shell with an 18° hole
# under four alternating radial point forces, as JSON on stdout (a quarter by symmetry):
#   awk -v n=N -f scripts/hemisphere-scene.awk          (n × n elements on the quarter)
# Node (i, j) at longitude lam_i = 90° i / n and latitude beta_j = 72° j / n on the sphere
# R = 10, id = i + (n + 1) j. Element coordinates x = R lam, y = R beta, so that shared nodes
# share their gradients: r_x = (−cos b sin l, cos b cos l, 0), r_y = (−sin b cos l,
# −sin b sin l, cos b), r_z = the outward normal (a doubly curved reference: F = J J0^-1).
# Symmetry planes y = 0 (lam = 0) and x = 0 (lam = 90°): the normal component of r, r_y, r_z
# fixed, and the in-plane components of r_x (it stays normal to the plane). One node's r.z
# is fixed against the rigid translation along z. Loads on the free equator (the quarter
# carries half of each): P_out = +P/2 e_x at (R, 0, 0), P_in = −P/2 e_y at (0, R, 0), P = 400.
BEGIN {
  if (!n) n = 8
  pi = 3.141592653589793; R = 10; h = 0.04; P = 400
  dl = (pi / 2) / n; db = (72 * pi / 180) / n
  printf "{\n  \"version\": 1,\n  \"name\": \"sze-hemisphere\",\n"
  printf "  \"description\": \"Sze, Liu & Lo (2004), test 3.4: hemispherical shell R = 10, h = 0.04, E = 6.825e7, nu = 0.3, with an 18 degree hole at the top, loaded on its free equator by four radial point forces P = 400 alternately outward and inward, 90 degrees apart. A quarter (symmetry planes x = 0 and y = 0, half of each load), %d x %d elements, written by scripts/hemisphere-scene.awk (a doubly curved reference). Tracked points P_out (outward load, displacement along +x) and P_in (inward load, along -y). docs/verification.md has the convergence table.\",\n", n, n
  printf "  \"mesh\": {\"kind\": \"nodes\", \"thickness\": %.17g,\n    \"nodes\": [\n", h
  for (j = 0; j <= n; ++j)
    for (i = 0; i <= n; ++i) {
      l = dl * i; b = db * j
      cl = cos(l); sl = sin(l); cb = cos(b); sb = sin(b)
      if (i == n) { cl = 0; sl = 1 }
      printf "      [%.17g, %.17g, %.17g, %.17g, %.17g, 0, %.17g, %.17g, %.17g, %.17g, %.17g, %.17g]%s\n", \
        R * cb * cl, R * cb * sl, R * sb, -cb * sl, cb * cl, -sb * cl, -sb * sl, cb, cb * cl, cb * sl, sb, \
        (j == n && i == n) ? "" : ","
    }
  printf "    ],\n    \"elements\": [\n"
  for (j = 0; j < n; ++j)
    for (i = 0; i < n; ++i) {
      A = i + (n + 1) * j
      printf "      {\"nodes\": [%d, %d, %d, %d], \"a\": %.17g, \"b\": %.17g}%s\n", A, A + 1, A + n + 2, A + n + 1, R * dl, R * db, \
        (j == n - 1 && i == n - 1) ? "" : ","
    }
  printf "    ]},\n"
  printf "  \"material\": {\"E\": 6.825e7, \"nu\": 0.3, \"rho\": 1.0},\n"
  printf "  \"constraints\": [\n    {\"nodes\": ["
  for (j = 0; j <= n; ++j) printf "%d%s", (n + 1) * j, j < n ? ", " : ""
  printf "], \"fix\": [\"r.y\", \"r_y.y\", \"r_z.y\", \"r_x.x\", \"r_x.z\"]},\n    {\"nodes\": ["
  for (j = 0; j <= n; ++j) printf "%d%s", n + (n + 1) * j, j < n ? ", " : ""
  printf "], \"fix\": [\"r.x\", \"r_y.x\", \"r_z.x\", \"r_x.y\", \"r_x.z\"]},\n"
  printf "    {\"nodes\": [%d], \"fix\": [\"r.z\"]}\n  ],\n", (n + 1) * n
  printf "  \"loads\": [\n    {\"kind\": \"point\", \"node\": 0, \"force\": [%.17g, 0, 0]},\n", P / 2
  printf "    {\"kind\": \"point\", \"node\": %d, \"force\": [0, %.17g, 0]}\n  ],\n", n, -P / 2
  printf "  \"analysis\": {\"kind\": \"static\", \"steps\": 40, \"newton_max_iter\": 60},\n"
  printf "  \"output\": {\"points\": [{\"name\": \"P_out\", \"element\": 0, \"xi\": 0, \"eta\": 0}, {\"name\": \"P_in\", \"element\": %d, \"xi\": 1, \"eta\": 0}]}\n}\n", n - 1
}
