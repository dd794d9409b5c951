// node --test: the viewer's maths (viewer/math.js) against the numbers of a run's structure.json
// and the payload its viewer.html carries. ERLANGEN_VIEWER_RUNS names a folder with the runs
// genus2/, torus/ (each `erlangen structure -o` output), made by tests/viewer/run_viewer_tests.py.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import * as M from '../../viewer/math.js';

const runs = process.env.ERLANGEN_VIEWER_RUNS;
if (!runs) throw new Error('ERLANGEN_VIEWER_RUNS is not set');

function load(name) {
  const dir = path.join(runs, name);
  const html = fs.readFileSync(path.join(dir, 'viewer.html'), 'utf8');
  const m = html.match(/<script id="erlangen-data" type="application\/json">([\s\S]*?)<\/script>/);
  assert.ok(m, 'viewer.html carries its payload');
  return { payload: JSON.parse(m[1]), structure: JSON.parse(fs.readFileSync(path.join(dir, 'structure.json'), 'utf8')) };
}

const g2 = load('genus2');
const generators = g2.structure.fuchsian_group.map((g) => M.su11FromJson(g.su11));
const names = g2.structure.fuchsian_group.map((g) => g.name);
const dist = (p, q) => M.distance(p, q);
const boundary = g2.payload.domain.boundary;
const point = (i) => [boundary[2 * i], boundary[2 * i + 1]];
// Sample points inside the domain: centroids (in the hyperboloid) of the payload's faces.
function interiorPoints(payload, count) {
  const s = payload.surface, out = [];
  const step = Math.max(1, Math.floor(s.faces.length / 3 / count));
  for (let f = 0; f < s.faces.length / 3; f += step) {
    const h = [0, 0, 0];
    for (let k = 0; k < 3; ++k) {
      const v = s.faces[3 * f + k];
      const p = M.poincareToHyperboloid([s.disk[2 * v], s.disk[2 * v + 1]]);
      for (let i = 0; i < 3; ++i) h[i] += p[i];
    }
    const n = Math.sqrt(h[2] * h[2] - h[0] * h[0] - h[1] * h[1]);
    out.push(M.hyperboloidToPoincare(h.map((x) => x / n)));
  }
  return out;
}

test('the Poincaré form of structure.json is the same Möbius map as its SU(1,1) form', () => {
  for (const g of g2.structure.fuchsian_group) {
    const a = M.su11FromJson(g.su11), b = M.su11FromRotationForm(g.poincare.rotation, g.poincare.z0);
    for (const z of [[0, 0], [0.3, -0.2], [-0.5, 0.6]]) assert.ok(M.C.abs(M.C.sub(M.apply(a, z), M.apply(b, z))) < 1e-12);
    assert.ok(Math.abs(M.C.norm2(a.a) - M.C.norm2(a.b) - 1) < 1e-9, 'in SU(1,1)');
  }
});

test("the Klein matrix M of a Möbius map φ satisfies M·β(z) ∝ β(φ(z)), and kleinFromSu11 gives structure.json's", () => {
  for (const g of g2.structure.fuchsian_group) {
    const phi = M.su11FromJson(g.su11);
    const computed = M.kleinFromSu11(phi);
    for (let i = 0; i < 3; ++i)
      for (let j = 0; j < 3; ++j) assert.ok(Math.abs(computed[i][j] - g.klein[i][j]) < 1e-9 * (1 + Math.abs(g.klein[i][j])));
    for (const z of [[0, 0], [0.2, 0.1], [-0.4, 0.3], [0.1, -0.7]]) {
      const v = M.matVec(g.klein, [...M.poincareToKlein(z), 1]);
      const w = M.poincareToKlein(M.apply(phi, z));
      // proportional: the cross products of (v) and (w, 1) vanish
      const scale = v[2];
      assert.ok(scale > 0);
      assert.ok(Math.abs(v[0] / scale - w[0]) < 1e-10 && Math.abs(v[1] / scale - w[1]) < 1e-10, `${g.name} at ${z}`);
    }
  }
});

test("each side map carries its partner side onto the side (payload's domain, structure.json's group)", () => {
  const n = boundary.length / 2;
  let worst = 0;
  for (const side of g2.payload.domain.sides) {
    const partner = g2.payload.domain.sides[side.partner];
    const T = M.sideMap(generators, names, side.label);
    assert.equal(side.count, partner.count, 'paired sides have as many vertices');
    for (let k = 0; k <= side.count; ++k) {
      // The side runs counter-clockwise, its partner the other way round.
      const p = point((partner.start + partner.count - k) % n), q = point((side.start + k) % n);
      worst = Math.max(worst, dist(M.apply(T, p), q));
    }
  }
  assert.ok(worst < 1e-9, `largest distance ${worst}`);
  assert.ok(worst <= 10 * g2.structure.layout.max_side_mismatch + 1e-12);
});

test('the tiles are their words: eta(l1 ... ln) = eta(ln) ... eta(l1) in the generators of structure.json', () => {
  for (const tile of g2.payload.tiles) {
    const g = M.wordElement(generators, tile.letters);
    const e = { a: [tile.su11[0], tile.su11[1]], b: [tile.su11[2], tile.su11[3]] };
    for (const z of [[0, 0], [0.3, 0.2]]) assert.ok(dist(M.apply(g, z), M.apply(e, z)) < 1e-8, tile.word);
    // and the tile's boundary is the domain's image (its first corner the image of the domain's)
    const c = tile.corners[0];
    const corner = [tile.boundary[2 * c], tile.boundary[2 * c + 1]];  // written with 9 digits
    assert.ok(M.C.abs(M.C.sub(M.apply(e, point(0)), corner)) < 1e-8, `${tile.word}: ${M.C.abs(M.C.sub(M.apply(e, point(0)), corner))}`);
  }
  assert.equal(g2.payload.tiles.length, g2.structure.universal_cover.tiles);
  assert.equal(g2.payload.tiles[0].word, '1');
});

test('the canonical relation holds for the generators: a1 b1 a1^-1 b1^-1 a2 b2 a2^-1 b2^-1 = 1', () => {
  const word = [1, 2, -1, -2, 3, 4, -3, -4];
  const r = M.wordElement(generators, word);
  for (const z of [[0, 0], [0.5, 0.1]]) assert.ok(dist(M.apply(r, z), z) < 1e-8);
});

test('model switches: Poincaré <-> Klein <-> hyperboloid <-> upper half-plane round trips; geodesics straight in Klein', () => {
  for (const z of [[0, 0], [0.3, 0.4], [-0.9, 0.05], [0.001, -0.999]]) {
    assert.ok(M.C.abs(M.C.sub(M.kleinToPoincare(M.poincareToKlein(z)), z)) < 1e-12);
    assert.ok(M.C.abs(M.C.sub(M.hyperboloidToPoincare(M.poincareToHyperboloid(z)), z)) < 1e-9);
    const w = M.poincareToHalfPlane(z);
    assert.ok(w[1] > 0, 'the disk goes to the upper half-plane');
    assert.ok(M.C.abs(M.C.sub(M.halfPlaneToPoincare(w), z)) < 1e-12);
    for (const model of ['poincare', 'klein', 'halfplane']) assert.ok(M.C.abs(M.C.sub(M.fromModel(model, M.toModel(model, z)), z)) < 1e-12);
  }
  // The Klein segment between two points maps to points whose distances add up (a geodesic).
  const p = [0.5, -0.2], q = [-0.3, 0.6], kp = M.poincareToKlein(p), kq = M.poincareToKlein(q);
  const mid = M.kleinToPoincare([(kp[0] + kq[0]) / 2, (kp[1] + kq[1]) / 2]);
  assert.ok(Math.abs(dist(p, mid) + dist(mid, q) - dist(p, q)) < 1e-12);
  // Distances agree with the upper half-plane's formula.
  const wp = M.poincareToHalfPlane(p), wq = M.poincareToHalfPlane(q);
  const uhp = Math.acosh(1 + M.C.norm2(M.C.sub(wp, wq)) / (2 * wp[1] * wq[1]));
  assert.ok(Math.abs(uhp - dist(p, q)) < 1e-12);
});

test('the drag recentring is an isometry sending p to q, and keeps the circle', () => {
  const p = [0.2, 0.3], q = [-0.4, 0.1];
  const T = M.translationFromTo(p, q);
  assert.ok(M.C.abs(M.C.sub(M.apply(T, p), q)) < 1e-12);
  for (const [a, b] of [[[0, 0], [0.5, 0.5]], [[0.7, -0.1], [-0.2, 0.2]]]) assert.ok(Math.abs(dist(M.apply(T, a), M.apply(T, b)) - dist(a, b)) < 1e-10);
  assert.ok(Math.abs(M.C.abs(M.apply(T, [Math.SQRT1_2, Math.SQRT1_2])) - 1) < 1e-12);
});

test('the reduction into the domain is invariant under the side maps: the texture has no seams', () => {
  const candidates = M.reductionCandidates(g2.payload.tiles);
  assert.ok(candidates.length >= 4 * names.length / 2 * 2, `the side neighbours are candidates (${candidates.length})`);
  let checked = 0, mismatched = 0;
  for (const w of interiorPoints(g2.payload, 300)) {
    const r = M.reduce(w, candidates);
    for (const g of generators)
      for (const h of [g, M.inverse(g)]) {
        const r2 = M.reduce(M.apply(h, w), candidates);
        ++checked;
        if (M.distance(r, r2) > 1e-7) ++mismatched;
      }
  }
  // Points where the orbit has two nearest points (the Dirichlet region's boundary) may reduce
  // either way; away from them the reduction is exact.
  assert.ok(mismatched <= checked * 0.01, `${mismatched} of ${checked} reductions differ`);
  // and the pattern value with it
  for (const w of interiorPoints(g2.payload, 50)) {
    const r = M.reduce(w, candidates);
    assert.ok(M.C.abs(r) <= M.C.abs(w) + 1e-12, 'the reduction never moves away from the centre');
  }
});

test('genus 1: the lattice of structure.json, and the texture doubly periodic', () => {
  const t = load('torus');
  const w1 = t.structure.lattice.periods[0], w2 = t.structure.lattice.periods[1];
  assert.deepEqual(t.payload.lattice.w1, w1);
  assert.deepEqual(t.payload.lattice.w2, w2);
  assert.deepEqual(t.payload.lattice.tau, t.structure.lattice.tau);
  for (const p of [[0.1, 0.2], [0.33, -0.71], [1.3, 0.05]]) {
    const c = M.flatCell(p, w1, w2);
    for (const [m, n] of [[1, 0], [0, 1], [-2, 3]]) {
      const q = [p[0] + m * w1[0] + n * w2[0], p[1] + m * w1[1] + n * w2[1]];
      assert.equal(M.flatCell(q, w1, w2), c);
    }
    const [u, v] = M.latticeCoordinates(p, w1, w2);
    assert.ok(Math.abs(u * w1[0] + v * w2[0] - p[0]) < 1e-12 && Math.abs(u * w1[1] + v * w2[1] - p[1]) < 1e-12);
  }
  // The side pairings are the lattice's translations: side X's vertices minus its partner's, reversed.
  const b = t.payload.domain.boundary, n = b.length / 2;
  for (const side of t.payload.domain.sides) {
    const partner = t.payload.domain.sides[side.partner];
    const shifts = [];
    for (let k = 0; k <= side.count; ++k) {
      const i = (side.start + k) % n, j = (partner.start + partner.count - k) % n;
      shifts.push([b[2 * i] - b[2 * j], b[2 * i + 1] - b[2 * j + 1]]);
    }
    const [u, v] = M.latticeCoordinates(shifts[0], w1, w2);
    assert.ok(Math.abs(u - Math.round(u)) < 1e-6 && Math.abs(v - Math.round(v)) < 1e-6, `${side.label}: a lattice vector`);
    for (const s of shifts) assert.ok(Math.hypot(s[0] - shifts[0][0], s[1] - shifts[0][1]) < 1e-6 * Math.hypot(...w1));
  }
});
