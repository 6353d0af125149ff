# Inextensible elastica of a cantilever under a fixed transverse tip force P (Euler):
# EI θ'' = −P cos θ, θ(0) = 0, θ'(L) = 0; shooting on θ'(0) (bisection), RK4 with n steps;
# prints −U and W of the tip (U = x(L) − L, W = z(L)).
function rhs(th, w, c) { dth = w; dw = -c * cos(th) }
function shoot(k0, c, L, n,   h, i, th, w, x, z, k1t, k1w, k2t, k2w, k3t, k3w, k4t, k4w) {
  h = L / n; th = 0; w = k0; x = 0; z = 0
  for (i = 0; i < n; ++i) {
    # x' = cos θ, z' = sin θ integrated with the same RK4 stages
    rhs(th, w, c); k1t = dth; k1w = dw; x1 = cos(th); z1 = sin(th)
    rhs(th + h / 2 * k1t, w + h / 2 * k1w, c); k2t = dth; k2w = dw; x2 = cos(th + h / 2 * k1t); z2 = sin(th + h / 2 * k1t)
    rhs(th + h / 2 * k2t, w + h / 2 * k2w, c); k3t = dth; k3w = dw; x3 = cos(th + h / 2 * k2t); z3 = sin(th + h / 2 * k2t)
    rhs(th + h * k3t, w + h * k3w, c); k4t = dth; k4w = dw; x4 = cos(th + h * k3t); z4 = sin(th + h * k3t)
    th += h / 6 * (k1t + 2 * k2t + 2 * k3t + k4t); w += h / 6 * (k1w + 2 * k2w + 2 * k3w + k4w)
    x += h / 6 * (x1 + 2 * x2 + 2 * x3 + x4); z += h / 6 * (z1 + 2 * z2 + 2 * z3 + z4)
  }
  tipx = x; tipz = z
  return w
}
function elastica(P, EI, L,   c, lo, hi, mid, i) {
  c = P / EI
  if (c == 0) { mU = 0; W = 0; return }
  lo = 0; hi = c * L  # θ'(0) in (0, c L]: the linear root curvature is the largest
  for (i = 0; i < 60; ++i) { mid = (lo + hi) / 2; if (shoot(mid, c, L, 2000) > 0) hi = mid; else lo = mid }
  shoot((lo + hi) / 2, c, L, 2000); mU = L - tipx; W = tipz
}
