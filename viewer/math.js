// The viewer's maths, as an ES module without dependencies (node --test imports it; the page
// inlines it). Points of the Poincaré disk are complex numbers [re, im]; a Möbius map of the disk
// is an SU(1,1) pair {a, b} acting as z -> (a z + b) / (conj(b) z + conj(a)), |a|^2 - |b|^2 = 1,
// the form structure.json's `su11` [[a, b], [b̄, ā]] gives. Klein points are β(z) = 2z / (1 + |z|^2);
// the Klein matrix of a Möbius map acts on homogeneous Klein coordinates (x, y, 1) (SO+(2,1),
// docs/structure.md). The upper half-plane is reached by the Cayley map w = i (1 + z) / (1 - z).

export const C = {
  add: (p, q) => [p[0] + q[0], p[1] + q[1]],
  sub: (p, q) => [p[0] - q[0], p[1] - q[1]],
  mul: (p, q) => [p[0] * q[0] - p[1] * q[1], p[0] * q[1] + p[1] * q[0]],
  conj: (p) => [p[0], -p[1]],
  scale: (p, s) => [p[0] * s, p[1] * s],
  norm2: (p) => p[0] * p[0] + p[1] * p[1],
  abs: (p) => Math.hypot(p[0], p[1]),
  div: (p, q) => {
    const d = q[0] * q[0] + q[1] * q[1];
    return [(p[0] * q[0] + p[1] * q[1]) / d, (p[1] * q[0] - p[0] * q[1]) / d];
  },
};

// ---- Möbius maps of the disk as SU(1,1) pairs ----

export const identity = () => ({ a: [1, 0], b: [0, 0] });

// structure.json's su11 entry [[a, b], [b̄, ā]] (each an [re, im] pair).
export function su11FromJson(m) {
  return { a: [m[0][0][0], m[0][0][1]], b: [m[0][1][0], m[0][1][1]] };
}

export function apply(g, z) {
  const num = C.add(C.mul(g.a, z), g.b);
  const den = C.add(C.mul(C.conj(g.b), z), C.conj(g.a));
  return C.div(num, den);
}

// (g h)(z) = g(h(z)).
export function compose(g, h) {
  // [[a, b], [b̄, ā]] [[c, d], [d̄, c̄]] = [[a c + b d̄, a d + b c̄], ...]
  return {
    a: C.add(C.mul(g.a, h.a), C.mul(g.b, C.conj(h.b))),
    b: C.add(C.mul(g.a, h.b), C.mul(g.b, C.conj(h.a))),
  };
}

export function inverse(g) {
  return { a: C.conj(g.a), b: C.scale(g.b, -1) };
}

// Rescales to |a|^2 - |b|^2 = 1 (against drift from many compositions).
export function normalized(g) {
  const det = C.norm2(g.a) - C.norm2(g.b);
  const s = 1 / Math.sqrt(det);
  return { a: C.scale(g.a, s), b: C.scale(g.b, s) };
}

// The hyperbolic translation along the diameter through p sending 0 to p: z -> (z + p) / (1 + p̄ z).
export function translationTo(p) {
  const s = 1 / Math.sqrt(1 - C.norm2(p));
  return { a: [s, 0], b: C.scale(p, s) };
}

// The translation along the geodesic through p and q sending p to q (drag recentring).
export function translationFromTo(p, q) {
  return normalized(compose(translationTo(q), inverse(translationTo(p))));
}

// structure.json's `poincare` form z -> e^{iθ}(z − z0)/(1 − z̄0 z) as an SU(1,1) pair.
export function su11FromRotationForm(rotation, z0) {
  // e^{iθ}(z − z0)/(1 − z̄0 z) = (e^{iθ/2} z − e^{iθ/2} z0) / (−e^{−iθ/2} z̄0 z + e^{−iθ/2}), scaled by 1/sqrt(1 − |z0|^2).
  const half = Math.atan2(rotation[1], rotation[0]) / 2;
  const e = [Math.cos(half), Math.sin(half)];
  const s = 1 / Math.sqrt(1 - C.norm2(z0));
  return { a: C.scale(e, s), b: C.scale(C.mul(e, z0), -s) };
}

// Hyperbolic distance in the Poincaré disk.
export function distance(p, q) {
  const d = C.norm2(C.sub(p, q));
  const x = 1 + (2 * d) / ((1 - C.norm2(p)) * (1 - C.norm2(q)));
  return Math.acosh(Math.max(1, x));
}

// ---- models ----

export function poincareToKlein(z) {
  return C.scale(z, 2 / (1 + C.norm2(z)));
}

export function kleinToPoincare(k) {
  return C.scale(k, 1 / (1 + Math.sqrt(Math.max(0, 1 - C.norm2(k)))));
}

// Hyperboloid point (x, y, t), t^2 - x^2 - y^2 = 1, of a disk point.
export function poincareToHyperboloid(z) {
  const r2 = C.norm2(z);
  const s = 1 / (1 - r2);
  return [2 * z[0] * s, 2 * z[1] * s, (1 + r2) * s];
}

export function hyperboloidToPoincare(h) {
  return [h[0] / (1 + h[2]), h[1] / (1 + h[2])];
}

// Cayley map of the disk onto the upper half-plane and back.
export function poincareToHalfPlane(z) {
  return C.div(C.mul([0, 1], C.add([1, 0], z)), C.sub([1, 0], z));
}

export function halfPlaneToPoincare(w) {
  return C.div(C.sub(w, [0, 1]), C.add(w, [0, 1]));
}

// The model's picture of a disk point ('poincare' | 'klein' | 'halfplane'), and back.
export function toModel(model, z) {
  if (model === 'klein') return poincareToKlein(z);
  if (model === 'halfplane') return poincareToHalfPlane(z);
  return z;
}

export function fromModel(model, w) {
  if (model === 'klein') return kleinToPoincare(w);
  if (model === 'halfplane') return halfPlaneToPoincare(w);
  return w;
}

// ---- Klein (Lorentz) matrices ----

// The Lorentz matrix (rows, acting on (x, y, t)) of a Möbius map: its columns are the images of
// the hyperboloid's basis, from the images of the origin and of the points at distance 1 on the
// axes, (sinh 1, 0, cosh 1) = sinh 1 e_x + cosh 1 e_t and likewise for e_y.
export function kleinFromSu11(g) {
  const s = Math.sinh(1), c = Math.cosh(1), r = Math.tanh(0.5);
  const et = poincareToHyperboloid(apply(g, [0, 0]));
  const hx = poincareToHyperboloid(apply(g, [r, 0]));
  const hy = poincareToHyperboloid(apply(g, [0, r]));
  const ex = hx.map((v, i) => (v - c * et[i]) / s);
  const ey = hy.map((v, i) => (v - c * et[i]) / s);
  return [0, 1, 2].map((i) => [ex[i], ey[i], et[i]]);
}

export function matVec(m, v) {
  return m.map((row) => row[0] * v[0] + row[1] * v[1] + row[2] * v[2]);
}

// M applied to the Klein point k (homogeneous (kx, ky, 1)), as a Klein point.
export function applyKlein(m, k) {
  const v = matVec(m, [k[0], k[1], 1]);
  return [v[0] / v[2], v[1] / v[2]];
}

// ---- words and the reduction into the domain ----

// A GroupWord (letters +-(g+1), the first acting first: eta(l1 ... ln) = eta(ln) o ... o eta(l1),
// group_word.hpp) as a Möbius map, from the generators' SU(1,1) pairs.
export function wordElement(generators, word) {
  let g = identity();
  for (const letter of word) {
    const x = generators[Math.abs(letter) - 1];
    g = compose(letter > 0 ? x : inverse(x), g);
  }
  return g;
}

// The side map T_X of a domain side labelled X ("a1", "a1^-1", "b2", ...), carrying the partner
// side X^-1 onto X: T_{a_i^-1} = eta(a_i), T_{a_i} = eta(a_i)^-1, T_{b_i} = eta(b_i),
// T_{b_i^-1} = eta(b_i)^-1 (fuchsian_group.hpp). `names` are the generators' names.
export function sideMap(generators, names, label) {
  const inv = label.endsWith('^-1');
  const name = inv ? label.slice(0, -3) : label;
  const g = generators[names.indexOf(name)];
  const isA = name[0] === 'a';
  // a: the generator itself is T of the reversed side; b: of the side itself.
  return isA === inv ? g : inverse(g);
}

// Reduction of a disk point into the Dirichlet region of the origin: among the points e(z) for
// the candidate elements e (the inverses of the cover's tile elements, the identity included),
// the one nearest the origin, repeated until no candidate brings it nearer. The result depends
// only on the orbit of z (wherever the candidates reach the orbit's nearest point), so a pattern
// drawn on it is invariant under the group: the cut's seams do not show.
export function reduce(z, candidates, maxRounds = 4) {
  let w = z;
  for (let round = 0; round < maxRounds; ++round) {
    let best = w, bestR = C.norm2(w);
    for (const e of candidates) {
      const p = apply(e, w);
      const r = C.norm2(p);
      if (r < bestR - 1e-15) best = p, bestR = r;
    }
    if (best === w) break;
    w = best;
  }
  return w;
}

// The invariant texture's value at a reduced point (mirrored by the fragment shader): rings of
// hyperbolic distance from the origin's orbit and angular sectors, as 0/1 cells.
export function patternCell(w) {
  const d = 2 * Math.atanh(Math.min(C.abs(w), 1 - 1e-16));
  const sector = Math.floor(((Math.atan2(w[1], w[0]) / (2 * Math.PI)) + 1) * 12) % 12;
  return (Math.floor(d / 0.35) + sector) % 2;
}

// ---- the flat torus ----

// Lattice coordinates (u, v) of p = u w1 + v w2.
export function latticeCoordinates(p, w1, w2) {
  const det = w1[0] * w2[1] - w1[1] * w2[0];
  return [(p[0] * w2[1] - p[1] * w2[0]) / det, (w1[0] * p[1] - w1[1] * p[0]) / det];
}

// The doubly periodic texture's cell at p (mirrored by the shader): a checkerboard of `n` x `n`
// cells per period parallelogram.
export function flatCell(p, w1, w2, n = 8) {
  const [u, v] = latticeCoordinates(p, w1, w2);
  const fu = u - Math.floor(u), fv = v - Math.floor(v);
  return (Math.floor(fu * n) + Math.floor(fv * n)) % 2;
}

// ---- screen transforms of the disk view ----

// The view's frame: the unit disk centred in a square canvas of side `size` pixels with a margin;
// the half-plane model shows x in [-span, span], y in [0, 2 span] instead.
export function viewFrame(width, height, model) {
  const size = Math.min(width, height);
  const radius = 0.46 * size;
  if (model === 'halfplane') {
    const span = 3;
    const scale = (0.46 * width) / span;
    return { model, cx: width / 2, cy: height - 0.06 * height, scale, radius };
  }
  return { model, cx: width / 2, cy: height / 2, scale: radius, radius };
}

export function modelToScreen(frame, w) {
  return [frame.cx + frame.scale * w[0], frame.cy - frame.scale * w[1]];
}

export function screenToModel(frame, s) {
  return [(s[0] - frame.cx) / frame.scale, (frame.cy - s[1]) / frame.scale];
}

// Even-odd point in polygon test (points as [x, y]).
export function insidePolygon(p, polygon) {
  let inside = false;
  for (let i = 0, j = polygon.length - 1; i < polygon.length; j = i++) {
    const [xi, yi] = polygon[i], [xj, yj] = polygon[j];
    if ((yi > p[1]) !== (yj > p[1]) && p[0] < ((xj - xi) * (p[1] - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

// The reduction's candidates for the payload's cover: the inverses of the elements of the tiles
// that touch the domain (a corner of theirs on a corner of the domain: the side neighbours and
// the tiles around the corners), nearest first; the shader and reduce() use the same list.
export function reductionCandidates(tiles, tolerance = 1e-6) {
  const cornersOf = (tile) => tile.corners.map((i) => [tile.boundary[2 * i], tile.boundary[2 * i + 1]]);
  const domain = cornersOf(tiles[0]);
  const out = [];
  for (const tile of tiles.slice(1)) {
    const touches = cornersOf(tile).some((p) => domain.some((q) => C.abs(C.sub(p, q)) < tolerance));
    if (touches) out.push(inverse({ a: [tile.su11[0], tile.su11[1]], b: [tile.su11[2], tile.su11[3]] }));
  }
  return out;
}
