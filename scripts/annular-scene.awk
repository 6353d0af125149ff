# Writes the scene of Sze, Liu & Lo (2004) test 3.3, the slit annular plate lifted by a line
# force, as JSON on stdout:  awk -v nr=NR -v nc=NC -f scripts/annular-scene.awk
# A polar grid: node (i, j) at radius R_i = 6 + 4 i / nr and angle phi_j = 2 pi j / nc,
# id = i + (nr + 1) j; the slit is between j = 0 (clamped) and j = nc (loaded): distinct
# nodes at the same place. Element coordinates x radial (a = 4 / nr) and y = R0 phi along the
# circumference (R0 = 8, b = R0 2 pi / nc), so that shared nodes share their gradients:
# r_x = e_r, r_y = (R / R0) e_phi, r_z = e_z (a curved reference: F = J J0^-1).
BEGIN {
  if (!nr) nr = 6
  if (!nc) nc = 48
  pi = 3.141592653589793; Ri = 6; Ro = 10; R0 = 8; h = 0.03; q = 0.8
  a = (Ro - Ri) / nr; b = R0 * 2 * pi / nc
  printf "{\n  \"version\": 1,\n  \"name\": \"sze-annular-plate\",\n"
  printf "  \"description\": \"Sze, Liu & Lo (2004), test 3.3: slit annular plate, inner radius 6, outer 10, h = 0.03, E = 21e6, nu = 0, clamped along the slit edge phi = 0 (all 12 coordinates), lifted by a transverse line force 0.8 per unit length (P_max = 3.2) along the other slit edge phi = 2 pi. Polar grid %d (radial) x %d (circumferential) written by scripts/annular-scene.awk (a curved reference: r_x = e_r, r_y = (R/8) e_phi). Tracked points A (loaded edge, inner radius) and B (loaded edge, outer radius). docs/verification.md has the convergence table.\",\n", nr, nc
  printf "  \"mesh\": {\"kind\": \"nodes\", \"thickness\": %.17g,\n    \"nodes\": [\n", h
  for (j = 0; j <= nc; ++j)
    for (i = 0; i <= nr; ++i) {
      R = Ri + (Ro - Ri) * i / nr; p = 2 * pi * j / nc
      c = cos(p); s = sin(p)
      if (j == nc) { c = 1; s = 0 }  # exactly at the slit
      if (j == nc / 2 && nc % 2 == 0) { c = -1; s = 0 }
      printf "      [%.17g, %.17g, 0, %.17g, %.17g, 0, %.17g, %.17g, 0, 0, 0, 1]%s\n", R * c, R * s, c, s, -R / R0 * s, R / R0 * c, \
        (j == nc && i == nr) ? "" : ","
    }
  printf "    ],\n    \"elements\": [\n"
  for (j = 0; j < nc; ++j)
    for (i = 0; i < nr; ++i) {
      A = i + (nr + 1) * j
      printf "      {\"nodes\": [%d, %d, %d, %d], \"a\": %.17g, \"b\": %.17g}%s\n", A, A + 1, A + nr + 2, A + nr + 1, a, b, \
        (j == nc - 1 && i == nr - 1) ? "" : ","
    }
  printf "    ]},\n"
  printf "  \"material\": {\"E\": 21e6, \"nu\": 0.0, \"rho\": 1.0},\n"
  printf "  \"constraints\": [{\"nodes\": ["
  for (i = 0; i <= nr; ++i) printf "%d%s", i, i < nr ? ", " : ""
  printf "], \"type\": \"clamp_normal\"}],\n  \"loads\": [\n"
  for (i = 0; i < nr; ++i)
    printf "    {\"kind\": \"line\", \"element\": %d, \"edge\": \"CD\", \"force\": [0, 0, %.17g]}%s\n", i + nr * (nc - 1), q, i < nr - 1 ? "," : ""
  printf "  ],\n  \"analysis\": {\"kind\": \"static\", \"steps\": 80, \"newton_max_iter\": 60},\n"
  printf "  \"output\": {\"points\": [{\"name\": \"A\", \"element\": %d, \"xi\": 0, \"eta\": 1}, {\"name\": \"B\", \"element\": %d, \"xi\": 1, \"eta\": 1}]}\n}\n", nr * (nc - 1), nr * (nc - 1) + nr - 1
}
