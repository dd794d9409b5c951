// viewer.html's page script: the linked surface (WebGL2) and disk (canvas 2D) views of the
// payload that render/viewer_page.cpp inlines (docs/viewer.md). The maths is in math.js.
import {
  C, apply, compose, inverse, identity, normalized, translationFromTo, toModel, fromModel, viewFrame,
  modelToScreen, screenToModel, insidePolygon, poincareToHyperboloid, poincareToKlein, kleinToPoincare,
  kleinFromSu11, reductionCandidates,
} from './math.js';

const data = JSON.parse(document.getElementById('erlangen-data').textContent);
const $ = (id) => document.getElementById(id);
const palette = [[31, 119, 180], [255, 127, 14], [44, 160, 44], [214, 39, 40], [148, 103, 189],
  [140, 86, 75], [227, 119, 194], [127, 127, 127], [188, 189, 34], [23, 190, 207]];
const hyperbolic = data.geometry === 'hyperbolic', flat = data.geometry === 'flat', spherical = data.geometry === 'spherical';
const su11 = (q) => ({ a: [q[0], q[1]], b: [q[2], q[3]] });
const fmt = (x, digits = 6) => (typeof x === 'number' ? (Math.abs(x) < 1e-3 && x !== 0 ? x.toExponential(2) : x.toPrecision(digits)) : String(x));

// ---------------------------------------------------------------- panel
function fillPanel() {
  const s = data.summary || {};
  const rows = [['genus', data.genus], ['input', `${data.input.vertices} vertices, ${data.input.faces} faces` +
    (data.input.doubled ? ` (${data.input.boundary_loops} boundary loops, doubled)` : '')]];
  if (s.flow) rows.push(['flow', `${s.flow.scheme || ''} ${s.flow.method || ''}, ${s.flow.iterations} iterations, max |K| ${fmt(s.flow.max_curvature_error, 3)}`]);
  if (hyperbolic) {
    if (s.relation_residual !== undefined) rows.push(['relation residual', fmt(s.relation_residual, 3)]);
    for (const g of data.generators) rows.push([`ℓ(${g.name})`, fmt(g.translation_length)]);
    rows.push(['tiles', data.tiles.length]);
  }
  if (flat) {
    const t = data.lattice.tau;
    rows.push(['τ', `${fmt(t[0], 8)} + ${fmt(t[1], 8)} i`]);
    if (s.lattice && s.lattice.tau_difference !== undefined) rows.push(['|τ − τ_form|', fmt(s.lattice.tau_difference, 3)]);
  }
  if (spherical && s.sphere) {
    for (const k of ['max_log_cross_ratio_error', 'inverted_faces']) if (s.sphere[k] !== undefined) rows.push([k.replaceAll('_', ' '), fmt(s.sphere[k], 3)]);
  }
  if (s.seconds) for (const [k, v] of Object.entries(s.seconds)) if (typeof v === 'number') rows.push([`${k} (s)`, fmt(v, 3)]);
  $('numbers').innerHTML = rows.map(([k, v]) => `<tr><td>${k}</td><td>${v}</td></tr>`).join('');
  $('links').innerHTML = data.files.filter((f) => f !== 'viewer.html').map((f) => `<li><a href="${encodeURI(f)}">${f}</a></li>`).join('');
  let title = `genus ${data.genus}: ` + (hyperbolic ? 'hyperbolic structure' : flat ? 'flat torus' : 'map to the sphere');
  $('title').textContent = `Erlangen viewer — ${title}`;
  if (data.decimation) {
    $('notice').textContent = `decimated for the page: ${data.decimation.shown_faces} of ${data.decimation.input_faces} faces shown`;
  }
}

// ---------------------------------------------------------------- disk view
const disk = {
  canvas: $('disk-canvas'),
  model: 'poincare',
  g: identity(),      // the recentring Möbius map (hyperbolic) or the pan offset (flat)
  pan: [0, 0], zoom: 1,
  geodesic: false,
  selected: -1,
  hover: null,        // a point of the domain (disk coordinates) whose images are marked
};

function diskFrame() {
  return viewFrame(disk.canvas.width, disk.canvas.height, disk.model);
}

// Disk coordinates -> screen (after the recentring and the model).
function diskToScreen(z) {
  if (hyperbolic) return modelToScreen(diskFrame(), clampModel(toModel(disk.model, apply(disk.g, z))));
  return flatToScreen(z);
}

function clampModel(w) {
  return [Math.max(-1e3, Math.min(1e3, w[0])), Math.max(-1e3, Math.min(1e3, w[1]))];
}

// Screen -> disk coordinates of the universal cover (undoing the recentring), or null outside.
function screenToDisk(p) {
  if (!hyperbolic) return screenToFlat(p);
  const w = screenToModel(diskFrame(), p);
  if (disk.model === 'halfplane' ? w[1] <= 0 : C.norm2(w) >= 1) return null;
  const z = fromModel(disk.model, w);
  return apply(inverse(disk.g), z);
}

function tileColour(t, alpha) {
  if (t === 0) return `rgba(250,250,250,1)`;
  const c = palette[t % 10];
  return `rgba(${c[0]},${c[1]},${c[2]},${alpha})`;
}

function pathOf(ctx, points, close = true) {
  ctx.beginPath();
  for (let i = 0; i < points.length; i += 2) {
    const s = diskToScreen([points[i], points[i + 1]]);
    if (i === 0) ctx.moveTo(s[0], s[1]); else ctx.lineTo(s[0], s[1]);
  }
  if (close) ctx.closePath();
}

// The side of the domain across which the tile of word l1 l2 ... was reached from its parent
// (group_word.hpp: the tile across side X of the tile of w is the tile of (letter of X) w, and
// letter a_i crosses a_i^-1, a_i^-1 crosses a_i, b_i crosses b_i, b_i^-1 crosses b_i^-1).
function crossedSide(letter) {
  const name = data.generators[Math.abs(letter) - 1].name;
  const side = (name[0] === 'a') === (letter > 0) ? name + '^-1' : name;
  return data.domain.sides.findIndex((s) => s.label === side);
}

function sidePoints(points, side) {
  const n = points.length / 2, out = [];
  for (let k = 0; k <= side.count; ++k) {
    const i = (side.start + k) % n;
    out.push(points[2 * i], points[2 * i + 1]);
  }
  return out;
}

// The 2D canvases are kept in software (willReadFrequently): a few hundred paths raster fast on
// the CPU, and a GPU canvas on a software GL (headless SwiftShader) took seconds a frame.
// One image of the hovered surface point in a tile of the disk view (screen coordinates).
function hoverMark(ctx, s) {
  ctx.fillStyle = 'rgb(230,0,0)';
  ctx.beginPath();
  ctx.arc(s[0], s[1], 3.5, 0, 2 * Math.PI);
  ctx.fill();
}

function drawDisk() {
  const ctx = disk.canvas.getContext('2d', { willReadFrequently: true });
  const W = disk.canvas.width, H = disk.canvas.height;
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, W, H);
  if (hyperbolic) drawHyperbolicDisk(ctx, W, H);
  else if (flat) drawFlatCover(ctx, W, H);
}

function drawHyperbolicDisk(ctx, W, H) {
  const frame = diskFrame();
  ctx.save();
  // The model's boundary, and a clip to the model's region.
  ctx.beginPath();
  if (disk.model === 'halfplane') ctx.rect(0, 0, W, frame.cy);
  else ctx.arc(frame.cx, frame.cy, frame.radius, 0, 2 * Math.PI);
  ctx.fillStyle = '#fbfbfb';
  ctx.fill();
  ctx.clip();
  for (let t = data.tiles.length - 1; t >= 0; --t) {
    const tile = data.tiles[t];
    pathOf(ctx, tile.boundary);
    ctx.fillStyle = tileColour(t, 0.55);
    ctx.fill();
    ctx.strokeStyle = 'rgb(40,40,40)';
    ctx.lineWidth = t === 0 ? 2.5 : 0.6;
    ctx.stroke();
  }
  // The domain's sides, each in its generator's colour pair, drawn over the tiles.
  const sel = disk.selected >= 0 ? data.tiles[disk.selected] : null;
  const highlighted = new Set();
  if (sel && sel.letters.length) {
    const k = crossedSide(sel.letters[0]);
    if (k >= 0) highlighted.add(k), highlighted.add(data.domain.sides[k].partner);
  }
  data.domain.sides.forEach((side, k) => {
    pathOf(ctx, sidePoints(data.domain.boundary, side), false);
    ctx.strokeStyle = highlighted.has(k) ? 'rgb(255,140,0)' : 'rgb(0,0,0)';
    ctx.lineWidth = highlighted.has(k) ? 5 : 2.5;
    ctx.stroke();
  });
  if (sel) {
    pathOf(ctx, sel.boundary);
    ctx.strokeStyle = 'rgb(220,0,0)';
    ctx.lineWidth = 3;
    ctx.stroke();
  }
  if (disk.geodesic) {
    const cs = data.geodesic.corners;
    const pts = [];
    for (let k = 0; k < cs.length; ++k) {
      const p = poincareToKlein(cs[k]), q = poincareToKlein(cs[(k + 1) % cs.length]);
      for (let i = 0; i < 48; ++i) {
        const s = i / 48;
        const z = kleinToPoincare([p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1])]);
        pts.push(z[0], z[1]);
      }
    }
    pathOf(ctx, pts);
    ctx.setLineDash([6, 4]);
    ctx.strokeStyle = 'rgb(0,60,200)';
    ctx.lineWidth = 2;
    ctx.stroke();
    ctx.setLineDash([]);
  }
  if (disk.hover) {
    for (const tile of data.tiles) hoverMark(ctx, diskToScreen(apply(su11(tile.su11), disk.hover)));
  }
  // Side labels, from the domain's side midpoints pulled towards its centre.
  ctx.fillStyle = '#000';
  ctx.font = 'bold 14px "DejaVu Sans", sans-serif';
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  const placed = [];
  for (const side of data.domain.sides) {
    const i = (side.start + Math.floor(side.count / 2)) % (data.domain.boundary.length / 2);
    const z = [0.9 * data.domain.boundary[2 * i], 0.9 * data.domain.boundary[2 * i + 1]];
    const s = diskToScreen(z);
    if (placed.some((p) => Math.hypot(p[0] - s[0], p[1] - s[1]) < 18)) continue;
    placed.push(s);
    ctx.fillText(side.label, s[0], s[1]);
  }
  ctx.restore();
  ctx.strokeStyle = '#000';
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  if (disk.model === 'halfplane') ctx.moveTo(0, frame.cy), ctx.lineTo(W, frame.cy);
  else ctx.arc(frame.cx, frame.cy, frame.radius, 0, 2 * Math.PI);
  ctx.stroke();
  ctx.fillStyle = '#333';
  ctx.font = '13px "DejaVu Sans", sans-serif';
  ctx.textAlign = 'left';
  ctx.textBaseline = 'top';
  const names = { poincare: 'Poincaré disk', klein: 'Klein disk', halfplane: 'upper half-plane' };
  ctx.fillText(`${names[disk.model]}: ${data.tiles.length} tiles of the universal cover`, 8, 6);
}

// ---- genus 1: the flat cover, 3x3 tiles of the lattice
const flatView = { box: null };
function flatTiles() {
  const tiles = [];
  for (let m = -1; m <= 1; ++m) for (let n = -1; n <= 1; ++n) tiles.push([m, n]);
  return tiles;
}
function flatShift(m, n) {
  const [w1, w2] = [data.lattice.w1, data.lattice.w2];
  return [m * w1[0] + n * w2[0], m * w1[1] + n * w2[1]];
}
function flatBox() {
  if (flatView.box) return flatView.box;
  let lo = [1e300, 1e300], hi = [-1e300, -1e300];
  const b = data.domain.boundary;
  for (const [m, n] of flatTiles()) {
    const s = flatShift(m, n);
    for (let i = 0; i < b.length; i += 2) {
      lo = [Math.min(lo[0], b[i] + s[0]), Math.min(lo[1], b[i + 1] + s[1])];
      hi = [Math.max(hi[0], b[i] + s[0]), Math.max(hi[1], b[i + 1] + s[1])];
    }
  }
  const half = 0.52 * Math.max(hi[0] - lo[0], hi[1] - lo[1]);
  flatView.box = { cx: (lo[0] + hi[0]) / 2, cy: (lo[1] + hi[1]) / 2, half };
  return flatView.box;
}
function flatToScreen(p) {
  const b = flatBox(), W = disk.canvas.width, H = disk.canvas.height;
  const scale = (Math.min(W, H) / 2 / b.half) * disk.zoom;
  return [W / 2 + (p[0] + disk.pan[0] - b.cx) * scale, H / 2 - (p[1] + disk.pan[1] - b.cy) * scale];
}
function screenToFlat(s) {
  const b = flatBox(), W = disk.canvas.width, H = disk.canvas.height;
  const scale = (Math.min(W, H) / 2 / b.half) * disk.zoom;
  return [(s[0] - W / 2) / scale + b.cx - disk.pan[0], -(s[1] - H / 2) / scale + b.cy - disk.pan[1]];
}
function shifted(points, s) {
  const out = new Array(points.length);
  for (let i = 0; i < points.length; i += 2) out[i] = points[i] + s[0], out[i + 1] = points[i + 1] + s[1];
  return out;
}
function drawFlatCover(ctx, W, H) {
  flatTiles().forEach(([m, n], t) => {
    pathOf(ctx, shifted(data.domain.boundary, flatShift(m, n)));
    const centre = m === 0 && n === 0;
    ctx.fillStyle = centre ? 'rgb(250,250,250)' : tileColour(t === 4 ? 0 : t, 0.55);
    ctx.fill();
    ctx.strokeStyle = 'rgb(40,40,40)';
    ctx.lineWidth = centre ? 2.5 : 0.8;
    ctx.stroke();
  });
  if (disk.selected >= 0) {
    const [m, n] = flatTiles()[disk.selected];
    pathOf(ctx, shifted(data.domain.boundary, flatShift(m, n)));
    ctx.strokeStyle = 'rgb(220,0,0)';
    ctx.lineWidth = 3;
    ctx.stroke();
  }
  if (disk.hover) {
    for (const [m, n] of flatTiles()) hoverMark(ctx, flatToScreen(C.add(disk.hover, flatShift(m, n))));
  }
  ctx.fillStyle = '#000';
  ctx.font = 'bold 14px "DejaVu Sans", sans-serif';
  ctx.textAlign = 'center';
  for (const side of data.domain.sides) {
    const i = (side.start + Math.floor(side.count / 2)) % (data.domain.boundary.length / 2);
    const s = flatToScreen([0.85 * data.domain.boundary[2 * i], 0.85 * data.domain.boundary[2 * i + 1]]);
    ctx.fillText(side.label, s[0], s[1]);
  }
  ctx.font = '13px "DejaVu Sans", sans-serif';
  ctx.textAlign = 'left';
  ctx.textBaseline = 'top';
  const t = data.lattice.tau;
  ctx.fillText(`flat torus: 3×3 tiles of the universal cover, τ = ${t[0].toFixed(6)} + ${t[1].toFixed(6)} i`, 8, 6);
}

// The tile under a screen point, or -1.
function tileAt(screen) {
  const z = screenToDisk(screen);
  if (!z) return -1;
  if (flat) {
    const tiles = flatTiles();
    for (let t = 0; t < tiles.length; ++t) {
      const s = flatShift(...tiles[t]);
      if (insidePolygon(C.sub(z, s), pairsOf(data.domain.boundary))) return t;
    }
    return -1;
  }
  for (let t = 0; t < data.tiles.length; ++t) if (insidePolygon(z, pairsOf(data.tiles[t].boundary))) return t;
  return -1;
}

const pairCache = new Map();
function pairsOf(points) {
  let p = pairCache.get(points);
  if (!p) {
    p = [];
    for (let i = 0; i < points.length; i += 2) p.push([points[i], points[i + 1]]);
    pairCache.set(points, p);
  }
  return p;
}

function matrixText(rows) {
  return rows.map((r) => r.map((x) => (x >= 0 ? ' ' : '') + x.toFixed(6)).join('  ')).join('\n');
}

function complexText(c) {
  return `${c[0].toFixed(6)} ${c[1] < 0 ? '−' : '+'} ${Math.abs(c[1]).toFixed(6)} i`;
}

function showTile(t) {
  disk.selected = t;
  const info = $('tile-info');
  if (t < 0) {
    info.textContent = 'click a tile in the disk';
  } else if (flat) {
    const [m, n] = flatTiles()[t];
    info.innerHTML = `<div id="tile-word">${m} w1 + ${n} w2</div><div>translation by ${complexText(flatShift(m, n))}</div>`;
  } else {
    const tile = data.tiles[t];
    const g = su11(tile.su11);
    const side = tile.letters.length ? data.domain.sides[crossedSide(tile.letters[0])] : null;
    info.innerHTML = `<div id="tile-word">${tile.word}</div><div>layer ${tile.layer}` +
      (side ? `, reached across side ${side.label} (paired with ${data.domain.sides[side.partner].label}, highlighted)` : ', the domain itself') +
      `</div><div>SU(1,1): z ↦ (a z + b) / (b̄ z + ā)</div><pre>a = ${complexText(g.a)}\nb = ${complexText(g.b)}</pre>` +
      `<div>Klein (SO⁺(2,1), on (x, y, 1))</div><pre>${matrixText(kleinFromSu11(g))}</pre>`;
  }
  drawDisk();
}

function setupDisk() {
  const c = disk.canvas;
  let down = null, last = null, moved = 0;
  c.addEventListener('mousedown', (e) => {
    down = [e.offsetX, e.offsetY];
    last = down;
    moved = 0;
  });
  window.addEventListener('mouseup', (e) => {
    if (down && moved < 4 && e.target === c) showTile(tileAt([e.offsetX, e.offsetY]));
    down = null;
  });
  c.addEventListener('mousemove', (e) => {
    if (!down) return;
    const p = [e.offsetX, e.offsetY];
    moved += Math.hypot(p[0] - last[0], p[1] - last[1]);
    if (hyperbolic) {
      const frame = diskFrame();
      const a = fromModel(disk.model, screenToModel(frame, last)), b = fromModel(disk.model, screenToModel(frame, p));
      if (C.norm2(a) < 0.998 && C.norm2(b) < 0.998 && isFinite(a[0]) && isFinite(b[0])) {
        disk.g = normalized(compose(translationFromTo(a, b), disk.g));
      }
    } else {
      const a = screenToFlat(last), b = screenToFlat(p);
      disk.pan = [disk.pan[0] + b[0] - a[0], disk.pan[1] + b[1] - a[1]];
    }
    last = p;
    drawDisk();
  });
  c.addEventListener('wheel', (e) => {
    if (!flat) return;
    e.preventDefault();
    disk.zoom *= Math.exp(-e.deltaY * 0.001);
    drawDisk();
  }, { passive: false });
  for (const r of document.querySelectorAll('input[name=model]')) {
    r.addEventListener('change', () => {
      disk.model = r.value;
      drawDisk();
    });
  }
  $('geodesic').addEventListener('change', (e) => {
    disk.geodesic = e.target.checked;
    drawDisk();
  });
  $('reset-disk').addEventListener('click', () => {
    disk.g = identity();
    disk.pan = [0, 0];
    disk.zoom = 1;
    drawDisk();
  });
  if (!hyperbolic) $('model-controls').hidden = true;
  if (flat) $('disk-hint').textContent = 'drag: pan · wheel: zoom · click a tile: its translation';
}

// ---------------------------------------------------------------- surface view (WebGL2)
const MAX_ELEMENTS = 128;
const vertexShader = `#version 300 es
in vec3 a_position; in vec3 a_normal; in vec3 a_disk; in vec3 a_colour;
uniform mat4 u_view, u_projection;
uniform float u_point;
uniform float u_bias;
out vec3 v_normal; out vec3 v_disk; out vec3 v_colour; out vec3 v_eye;
void main() {
  vec4 eye = u_view * vec4(a_position, 1.0);
  v_eye = eye.xyz;
  v_normal = mat3(u_view) * a_normal;
  v_disk = a_disk;
  v_colour = a_colour;
  gl_Position = u_projection * eye;
  gl_Position.z -= u_bias * gl_Position.w;  // loops and markers drawn just in front of the surface
  gl_PointSize = u_point;
}`;
const fragmentShader = `#version 300 es
precision highp float;
in vec3 v_normal; in vec3 v_disk; in vec3 v_colour; in vec3 v_eye;
uniform int u_mode;      // 0 hyperbolic texture, 1 flat texture, 2 vertex colour, 3 plain, 4 unlit colour
uniform vec4 u_elements[${MAX_ELEMENTS}];
uniform int u_count;
uniform float u_inner;   // |w|^2 below which w is in the Dirichlet region already
uniform vec2 u_w1, u_w2;
out vec4 colour;
vec2 cmul(vec2 a, vec2 b) { return vec2(a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x); }
vec2 cdiv(vec2 a, vec2 b) { return vec2(a.x * b.x + a.y * b.y, a.y * b.x - a.x * b.y) / dot(b, b); }
vec2 mobius(vec4 e, vec2 z) {
  return cdiv(cmul(e.xy, z) + e.zw, cmul(vec2(e.z, -e.w), z) + vec2(e.x, -e.y));
}
void main() {
  vec3 base;
  if (u_mode == 4) { colour = vec4(v_colour, 1.0); return; }
  if (u_mode == 0) {
    vec2 k = v_disk.xy / v_disk.z;                      // Klein (hyperboloid coordinates interpolated)
    vec2 w = k / (1.0 + sqrt(max(0.0, 1.0 - dot(k, k))));  // Poincaré
    for (int round = 0; round < 4 && dot(w, w) > u_inner; ++round) {  // into the Dirichlet region of the origin
      vec2 best = w; float r = dot(w, w); bool moved = false;
      for (int i = 0; i < u_count; ++i) {
        vec2 p = mobius(u_elements[i], w);
        float q = dot(p, p);
        if (q < r - 1e-6) { best = p; r = q; moved = true; }
      }
      w = best;
      if (!moved) break;
    }
    float d = 2.0 * atanh(min(length(w), 0.999999));
    float sector = mod(floor((atan(w.y, w.x) / 6.28318530718 + 1.0) * 12.0), 12.0);
    float cell = mod(floor(d / 0.35) + sector, 2.0);
    float ring = fract(d / 0.35);
    base = mix(vec3(0.93, 0.80, 0.45), vec3(0.25, 0.45, 0.75), cell);
    base *= 0.85 + 0.15 * smoothstep(0.0, 0.08, min(ring, 1.0 - ring));
  } else if (u_mode == 1) {
    float det = u_w1.x * u_w2.y - u_w1.y * u_w2.x;
    vec2 p = v_disk.xy;
    vec2 uv = vec2(p.x * u_w2.y - p.y * u_w2.x, u_w1.x * p.y - u_w1.y * p.x) / det;
    vec2 f = fract(uv) * 8.0;
    float cell = mod(floor(f.x) + floor(f.y), 2.0);
    base = mix(vec3(0.93, 0.80, 0.45), vec3(0.25, 0.55, 0.45), cell);
  } else if (u_mode == 2) {
    base = v_colour;
  } else {
    base = vec3(0.72, 0.76, 0.82);
  }
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  float light = 0.35 + 0.65 * abs(dot(n, normalize(-v_eye)));
  colour = vec4(base * light, 1.0);
}`;

function compile(gl, type, source) {
  const s = gl.createShader(type);
  gl.shaderSource(s, source);
  gl.compileShader(s);
  if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s));
  return s;
}

function makeView(canvas) {
  const gl = canvas.getContext('webgl2', { antialias: true, preserveDrawingBuffer: true });
  if (!gl) return null;
  const program = gl.createProgram();
  gl.attachShader(program, compile(gl, gl.VERTEX_SHADER, vertexShader));
  gl.attachShader(program, compile(gl, gl.FRAGMENT_SHADER, fragmentShader));
  gl.linkProgram(program);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(program));
  const view = { gl, canvas, program, objects: [], yaw: 0.6, pitch: 0.35, distance: 3, target: [0, 0, 0], radius: 1, uniforms: {} };
  for (const u of ['u_view', 'u_projection', 'u_point', 'u_bias', 'u_mode', 'u_elements', 'u_count', 'u_inner', 'u_w1', 'u_w2'])
    view.uniforms[u] = gl.getUniformLocation(program, u);
  return view;
}

// An object: attribute arrays (Float32Array, 3 per vertex) and optional indices.
function addObject(view, { position, normal, disk: diskAttr, colour, indices, primitive, mode, point = 1 }) {
  const gl = view.gl;
  const vao = gl.createVertexArray();
  gl.bindVertexArray(vao);
  const n = position.length / 3;
  const attrs = { a_position: position, a_normal: normal || new Float32Array(3 * n), a_disk: diskAttr || new Float32Array(3 * n), a_colour: colour || new Float32Array(3 * n) };
  for (const [name, array] of Object.entries(attrs)) {
    const loc = gl.getAttribLocation(view.program, name);
    if (loc < 0) continue;
    const buffer = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    gl.bufferData(gl.ARRAY_BUFFER, array, gl.STATIC_DRAW);
    gl.enableVertexAttribArray(loc);
    gl.vertexAttribPointer(loc, 3, gl.FLOAT, false, 0, 0);
  }
  let count = n;
  if (indices) {
    const ib = gl.createBuffer();
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ib);
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, indices, gl.STATIC_DRAW);
    count = indices.length;
  }
  gl.bindVertexArray(null);
  const object = { vao, count, indexed: !!indices, primitive, mode, point, visible: true };
  view.objects.push(object);
  return object;
}

function fit(view, position) {
  let lo = [1e300, 1e300, 1e300], hi = [-1e300, -1e300, -1e300];
  for (let i = 0; i < position.length; i += 3)
    for (let k = 0; k < 3; ++k) lo[k] = Math.min(lo[k], position[i + k]), hi[k] = Math.max(hi[k], position[i + k]);
  view.target = [0, 1, 2].map((k) => (lo[k] + hi[k]) / 2);
  view.radius = 0.5 * Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) || 1;
  view.home = { target: view.target.slice(), yaw: view.yaw, pitch: view.pitch };
  view.distance = 2.6 * view.radius;
}

function matrices(view) {
  const { yaw, pitch, distance, target } = view;
  const eye = [target[0] + distance * Math.cos(pitch) * Math.sin(yaw), target[1] + distance * Math.sin(pitch),
    target[2] + distance * Math.cos(pitch) * Math.cos(yaw)];
  const f = normalize3(sub3(target, eye));
  const r = normalize3(cross3(f, [0, 1, 0]));
  const u = cross3(r, f);
  const viewM = [r[0], u[0], -f[0], 0, r[1], u[1], -f[1], 0, r[2], u[2], -f[2], 0,
    -dot3(r, eye), -dot3(u, eye), dot3(f, eye), 1];
  const aspect = view.canvas.width / view.canvas.height, fov = 0.7;
  const near = Math.max(distance - 2 * view.radius, distance * 0.01), far = distance + 2 * view.radius;
  const t = 1 / Math.tan(fov / 2);
  const proj = [t / aspect, 0, 0, 0, 0, t, 0, 0, 0, 0, (far + near) / (near - far), -1, 0, 0, (2 * far * near) / (near - far), 0];
  return { viewM, proj, eye, r, u, f, t, aspect };
}
const sub3 = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot3 = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross3 = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const normalize3 = (a) => { const l = Math.hypot(...a) || 1; return [a[0] / l, a[1] / l, a[2] / l]; };

function render(view) {
  const gl = view.gl;
  gl.viewport(0, 0, view.canvas.width, view.canvas.height);
  gl.clearColor(1, 1, 1, 1);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  gl.enable(gl.DEPTH_TEST);
  gl.useProgram(view.program);
  const m = matrices(view);
  gl.uniformMatrix4fv(view.uniforms.u_view, false, m.viewM);
  gl.uniformMatrix4fv(view.uniforms.u_projection, false, m.proj);
  if (view.elements) {
    gl.uniform4fv(view.uniforms.u_elements, view.elements);
    gl.uniform1i(view.uniforms.u_count, view.elements.length / 4);
    gl.uniform1f(view.uniforms.u_inner, view.inner);
  }
  if (view.lattice) gl.uniform2fv(view.uniforms.u_w1, view.lattice[0]), gl.uniform2fv(view.uniforms.u_w2, view.lattice[1]);
  for (const o of view.objects) {
    if (!o.visible) continue;
    gl.uniform1i(view.uniforms.u_mode, typeof o.mode === 'function' ? o.mode() : o.mode);
    gl.uniform1f(view.uniforms.u_point, o.point);
    gl.uniform1f(view.uniforms.u_bias, o.primitive === gl.TRIANGLES ? 0 : 0.002);
    if (o.primitive === gl.TRIANGLES) gl.enable(gl.POLYGON_OFFSET_FILL), gl.polygonOffset(1, 1);
    else gl.disable(gl.POLYGON_OFFSET_FILL);
    gl.bindVertexArray(o.vao);
    if (o.indexed) gl.drawElements(o.primitive, o.count, gl.UNSIGNED_INT, 0);
    else gl.drawArrays(o.primitive, 0, o.count);
  }
  gl.bindVertexArray(null);
}

// The hovered point, drawn on a 2D canvas over the 3D view (so hovering never redraws the 3D frame).
function drawOverlay(view) {
  const c = $('surface-overlay'), ctx = c.getContext('2d', { willReadFrequently: true });
  ctx.clearRect(0, 0, c.width, c.height);
  if (!state.marker || view !== state.surface) return;
  const m = matrices(view), p = state.marker;
  const eye = [0, 1, 2, 3].map((i) => m.viewM[i] * p[0] + m.viewM[4 + i] * p[1] + m.viewM[8 + i] * p[2] + m.viewM[12 + i]);
  const cl = [0, 1, 2, 3].map((i) => m.proj[i] * eye[0] + m.proj[4 + i] * eye[1] + m.proj[8 + i] * eye[2] + m.proj[12 + i] * eye[3]);
  const x = ((cl[0] / cl[3] + 1) / 2) * c.width, y = ((1 - cl[1] / cl[3]) / 2) * c.height;
  ctx.fillStyle = 'rgb(230,0,0)';
  ctx.strokeStyle = '#fff';
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  ctx.arc(x, y, 4.5, 0, 2 * Math.PI);
  ctx.fill();
  ctx.stroke();
}

function scheduleRender(view) {
  if (view.pending) return;
  view.pending = true;
  requestAnimationFrame(() => {
    view.pending = false;
    render(view);
    drawOverlay(view);
  });
}

// Orbit, pan and zoom; `onHover(ray)` is called on plain mouse moves.
function setupCamera(view, onHover) {
  const c = view.canvas;
  let down = null;
  c.addEventListener('contextmenu', (e) => e.preventDefault());
  c.addEventListener('mousedown', (e) => (down = { x: e.offsetX, y: e.offsetY, pan: e.button === 2 || e.shiftKey }));
  window.addEventListener('mouseup', () => (down = null));
  c.addEventListener('mousemove', (e) => {
    if (down) {
      const dx = e.offsetX - down.x, dy = e.offsetY - down.y;
      down.x = e.offsetX, down.y = e.offsetY;
      if (down.pan) {
        const m = matrices(view), s = (view.distance * 2) / (m.t * c.height);
        view.target = view.target.map((v, k) => v - s * dx * m.r[k] + s * dy * m.u[k]);
      } else {
        view.yaw -= dx * 0.01;
        view.pitch = Math.max(-1.5, Math.min(1.5, view.pitch + dy * 0.01));
      }
      scheduleRender(view);
    } else if (onHover) {
      onHover(rayAt(view, e.offsetX, e.offsetY));
    }
  });
  c.addEventListener('mouseleave', () => onHover && onHover(null));
  c.addEventListener('wheel', (e) => {
    e.preventDefault();
    view.distance *= Math.exp(e.deltaY * 0.001);
    scheduleRender(view);
  }, { passive: false });
}

function rayAt(view, x, y) {
  const m = matrices(view);
  const nx = (2 * x) / view.canvas.width - 1, ny = 1 - (2 * y) / view.canvas.height;
  const d = normalize3([0, 1, 2].map((k) => m.f[k] + (nx * m.aspect * m.r[k] + ny * m.u[k]) / m.t));
  return { origin: m.eye, direction: d };
}

// The nearest hit of a ray with the triangles (Möller-Trumbore): {face, u, v} or null.
function intersect(ray, position, faces) {
  let best = null, bestT = Infinity;
  const o = ray.origin, d = ray.direction;
  for (let f = 0; f < faces.length; f += 3) {
    const i0 = 3 * faces[f], i1 = 3 * faces[f + 1], i2 = 3 * faces[f + 2];
    const e1x = position[i1] - position[i0], e1y = position[i1 + 1] - position[i0 + 1], e1z = position[i1 + 2] - position[i0 + 2];
    const e2x = position[i2] - position[i0], e2y = position[i2 + 1] - position[i0 + 1], e2z = position[i2 + 2] - position[i0 + 2];
    const px = d[1] * e2z - d[2] * e2y, py = d[2] * e2x - d[0] * e2z, pz = d[0] * e2y - d[1] * e2x;
    const det = e1x * px + e1y * py + e1z * pz;
    if (Math.abs(det) < 1e-20) continue;
    const inv = 1 / det;
    const tx = o[0] - position[i0], ty = o[1] - position[i0 + 1], tz = o[2] - position[i0 + 2];
    const u = (tx * px + ty * py + tz * pz) * inv;
    if (u < 0 || u > 1) continue;
    const qx = ty * e1z - tz * e1y, qy = tz * e1x - tx * e1z, qz = tx * e1y - ty * e1x;
    const v = (d[0] * qx + d[1] * qy + d[2] * qz) * inv;
    if (v < 0 || u + v > 1) continue;
    const t = (e2x * qx + e2y * qy + e2z * qz) * inv;
    if (t > 0 && t < bestT) bestT = t, best = { face: f / 3, u, v };
  }
  return best;
}

function vertexNormals(position, faces, surfaceVertex) {
  const n = position.length / 3;
  const ids = surfaceVertex || Array.from({ length: n }, (_, i) => i);
  const acc = new Map();
  for (let f = 0; f < faces.length; f += 3) {
    const a = faces[f], b = faces[f + 1], c = faces[f + 2];
    const p = (i) => [position[3 * i], position[3 * i + 1], position[3 * i + 2]];
    const nf = cross3(sub3(p(b), p(a)), sub3(p(c), p(a)));
    for (const v of [a, b, c]) {
      const s = acc.get(ids[v]) || [0, 0, 0];
      acc.set(ids[v], [s[0] + nf[0], s[1] + nf[1], s[2] + nf[2]]);
    }
  }
  const out = new Float32Array(3 * n);
  for (let v = 0; v < n; ++v) out.set(normalize3(acc.get(ids[v]) || [0, 0, 1]), 3 * v);
  return out;
}

const state = { surface: null, texture: true, marker: null };  // marker: the hovered 3D point

function setupSurface() {
  const view = makeView($('surface-canvas'));
  if (!view) {
    $('notice').textContent = 'WebGL2 is not available: the 3D view is off';
    return;
  }
  state.surface = view;
  const gl = view.gl;
  if (spherical) return setupSphereSurface(view);
  const s = data.surface;
  if (!s.has_positions) {
    $('surface-hint').textContent = 'the structure was computed without vertex positions: no 3D view';
    return;
  }
  const position = new Float32Array(s.positions);
  const faces = new Uint32Array(s.faces);
  const nv = position.length / 3;
  const attr = new Float32Array(3 * nv);
  for (let v = 0; v < nv; ++v) {
    const z = [s.disk[2 * v], s.disk[2 * v + 1]];
    attr.set(hyperbolic ? poincareToHyperboloid(z) : [z[0], z[1], 1], 3 * v);
  }
  const surfaceObject = addObject(view, {
    position, normal: vertexNormals(position, faces, s.vertex), disk: attr, indices: faces, primitive: gl.TRIANGLES,
    mode: () => (state.texture ? (hyperbolic ? 0 : 1) : 3),
  });
  if (hyperbolic) {
    // The reduction's candidates: the inverses of the elements of the tiles touching the domain.
    const elements = [];
    const candidates = reductionCandidates(data.tiles).slice(0, MAX_ELEMENTS);
    for (const g of candidates) elements.push(g.a[0], g.a[1], g.b[0], g.b[1]);
    view.elements = new Float32Array(elements);
    // Within half the shortest distance from the origin to its images no candidate brings a point nearer.
    const shortest = Math.min(...candidates.map((g) => 2 * Math.atanh(Math.min(C.abs(apply(g, [0, 0])), 1 - 1e-16))));
    view.inner = Math.tanh(shortest / 4) ** 2 * 0.999;
  } else {
    view.lattice = [data.lattice.w1, data.lattice.w2];
  }
  const loopObjects = [];
  for (const loop of data.loops) {
    const p = new Float32Array(loop.points);
    const colour = new Float32Array(p.length);
    for (let i = 0; i < p.length; i += 3) colour.set(loop.color.map((c) => c / 255), i);
    loopObjects.push(addObject(view, { position: p, colour, primitive: gl.LINE_STRIP, mode: 4 }));
  }
  if (data.base_point) addObject(view, { position: new Float32Array(data.base_point), colour: new Float32Array([0, 0, 0]), primitive: gl.POINTS, mode: 4, point: 9 });
  fit(view, position);
  setupCamera(view, (ray) => {
    const hit = ray && intersect(ray, position, faces);
    if (!hit) {
      disk.hover = null;
      state.marker = null;
    } else {
      const f = 3 * hit.face, w = [1 - hit.u - hit.v, hit.u, hit.v];
      const idx = [faces[f], faces[f + 1], faces[f + 2]];
      const mix = (array, k) => w[0] * array[3 * idx[0] + k] + w[1] * array[3 * idx[1] + k] + w[2] * array[3 * idx[2] + k];
      const h = [mix(attr, 0), mix(attr, 1), mix(attr, 2)];
      disk.hover = hyperbolic ? kleinToPoincare([h[0] / h[2], h[1] / h[2]]) : [h[0], h[1]];
      state.marker = [mix(position, 0), mix(position, 1), mix(position, 2)];
    }
    drawOverlay(view);
    drawDisk();
  });
  $('texture').addEventListener('change', (e) => { state.texture = e.target.checked; scheduleRender(view); });
  $('loops').addEventListener('change', (e) => { for (const o of loopObjects) o.visible = e.target.checked; scheduleRender(view); });
  $('reset-surface').addEventListener('click', () => {
    Object.assign(view, { yaw: view.home.yaw, pitch: view.home.pitch, target: view.home.target.slice(), distance: 2.6 * view.radius });
    scheduleRender(view);
  });
  if (flat) $('texture-label').textContent = 'doubly periodic texture';
  void surfaceObject;
  render(view);
}

// ---- genus 0: the sphere in both views, coloured by chart or by area distortion
function distortionColour(x) {
  // Diverging blue - white - red over log ratios in [-2, 2].
  const t = Math.max(-1, Math.min(1, x / 2)), g = 0.86;  // light grey at no distortion
  return t < 0 ? [g + t * (g - 0.1), g + t * (g - 0.3), g + t * (g - 1)] : [g + t * (1 - g), g - t * (g - 0.3), g - t * (g - 0.1)];
}

function setupSphereSurface(view) {
  const gl = view.gl;
  const sp = data.sphere;
  $('loops').parentElement.hidden = true;
  $('texture').parentElement.hidden = true;
  const select = $('sphere-colour');
  select.hidden = false;
  if (!sp.distortion) select.querySelector('option[value=distortion]').disabled = true;
  // Unindexed: one colour per face.
  const nf = sp.faces.length / 3;
  const position = new Float32Array(9 * nf), normal = new Float32Array(9 * nf);
  for (let f = 0; f < nf; ++f)
    for (let k = 0; k < 3; ++k) {
      const v = sp.faces[3 * f + k];
      const p = [sp.positions[3 * v], sp.positions[3 * v + 1], sp.positions[3 * v + 2]];
      position.set(p, 9 * f + 3 * k);
      normal.set(p, 9 * f + 3 * k);
    }
  const colours = (kind) => {
    const c = new Float32Array(9 * nf);
    for (let f = 0; f < nf; ++f) {
      const rgb = kind === 'distortion' ? distortionColour(sp.distortion[f]) : sp.charts[sp.chart[f]].color.map((x) => x / 255);
      for (let k = 0; k < 3; ++k) c.set(rgb, 9 * f + 3 * k);
    }
    return c;
  };
  const object = addObject(view, { position, normal, colour: colours('chart'), primitive: gl.TRIANGLES, mode: 2 });
  fit(view, position);
  setupCamera(view, null);
  select.addEventListener('change', () => {
    view.objects = [];
    addObject(view, { position, normal, colour: colours(select.value), primitive: gl.TRIANGLES, mode: 2 });
    render(view);
  });
  void object;
  render(view);
  // The right-hand view: the six charts' legend and the distortion's range over a flat map
  // (equirectangular) of the sphere.
  drawSphereMap();
}

function drawSphereMap() {
  const c = disk.canvas, ctx = c.getContext('2d', { willReadFrequently: true });
  const sp = data.sphere, W = c.width, H = c.height;
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, W, H);
  const mapH = H * 0.42;
  const lonlat = (v) => {
    const x = sp.positions[3 * v], y = sp.positions[3 * v + 1], z = sp.positions[3 * v + 2];
    return [Math.atan2(y, x), Math.asin(Math.max(-1, Math.min(1, z)))];
  };
  const draw = (top, colourOf, title) => {
    ctx.fillStyle = '#333';
    ctx.font = '13px "DejaVu Sans", sans-serif';
    ctx.textBaseline = 'top';
    ctx.fillText(title, 8, top);
    for (let f = 0; f < sp.faces.length / 3; ++f) {
      const pts = [0, 1, 2].map((k) => lonlat(sp.faces[3 * f + k]));
      const lons = pts.map((p) => p[0]);
      if (Math.max(...lons) - Math.min(...lons) > Math.PI) continue;  // across the date line
      ctx.beginPath();
      pts.forEach(([lon, lat], k) => {
        const x = 10 + ((lon + Math.PI) / (2 * Math.PI)) * (W - 20), y = top + 20 + ((Math.PI / 2 - lat) / Math.PI) * (mapH - 24);
        if (k === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
      });
      ctx.closePath();
      const rgb = colourOf(f).map((x) => Math.round(255 * x));
      ctx.fillStyle = ctx.strokeStyle = `rgb(${rgb[0]},${rgb[1]},${rgb[2]})`;
      ctx.lineWidth = 0.5;
      ctx.fill();
      ctx.stroke();
    }
  };
  draw(6, (f) => sp.charts[sp.chart[f]].color.map((x) => x / 255), 'the sphere (longitude, latitude), coloured by cube chart');
  ctx.font = 'bold 13px "DejaVu Sans", sans-serif';
  sp.charts.forEach((ch, k) => {
    ctx.fillStyle = `rgb(${ch.color.join(',')})`;
    ctx.fillText(`chart ${ch.name}`, 10 + k * 88, mapH + 6);
  });
  if (sp.distortion) draw(mapH + 30, (f) => distortionColour(sp.distortion[f]), 'area distortion log(image share / input share): blue < 0 < red, ±2 saturated');
  else {
    ctx.fillStyle = '#333';
    ctx.font = '13px "DejaVu Sans", sans-serif';
    ctx.fillText('area distortion: not available for this run (the map subdivided or doubled the input)', 8, mapH + 40);
  }
}

// ---------------------------------------------------------------- start
fillPanel();
if (!spherical) setupDisk();
else {
  $('model-controls').hidden = true;
  $('reset-disk').hidden = true;
  $('disk-hint').textContent = 'the map to the sphere; the 3D view turns it';
}
let error = null;
try {
  setupSurface();
} catch (e) {
  error = String(e);
  $('notice').textContent = 'the 3D view failed: ' + error;
}
if (!spherical) drawDisk();
// For the browser tests (tests/viewer/): the views' state and the frame of the disk view.
window.erlangenViewer = {
  ready: true, error, data, disk, diskFrame, diskToScreen, tileAt, showTile,
  webgl: !!(state.surface && state.surface.gl),
  // Milliseconds of one 3D frame, drawn to the end (gl.finish).
  timeFrame: () => {
    if (!state.surface) return null;
    const t = performance.now();
    render(state.surface);
    const gl = state.surface.gl;
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));  // waits for the frame
    return performance.now() - t;
  },
};
