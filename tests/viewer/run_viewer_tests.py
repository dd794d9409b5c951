#!/usr/bin/env python3
"""The viewer's tests (ctest Viewer.NodeMaths and Viewer.Browser, tests/CMakeLists.txt).

    run_viewer_tests.py node|browser --erlangen BUILD/erlangen --work DIR

Both first run `erlangen structure` on three built-in surfaces (genus 2, torus, sphere) into
DIR/runs/. `node` then runs `node --test tests/viewer/` (viewer/math.js against structure.json);
`browser` opens each viewer.html in Debian's chromium, headless, over the DevTools protocol, and
asserts on screenshots what a person would see; the screenshots land in DIR/screenshots/.
Exit status 77 (ctest SKIP_RETURN_CODE) when node or chromium is missing.
"""

import argparse
import json
import math
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SKIP = 77


def run(cmd):
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)


def make_runs(erlangen, work):
    runs = os.path.join(work, "runs")
    os.makedirs(runs, exist_ok=True)
    for name, args in (("genus2", ["genus", "--genus", "2", "--faces", "3000"]), ("torus", ["torus", "--faces", "2000"]),
                       ("sphere", ["sphere", "--faces", "1000"])):
        mesh = os.path.join(runs, name + ".obj")
        run([erlangen, "-q", "generate", *args, "-o", mesh])
        run([erlangen, "-q", "structure", mesh, "-o", os.path.join(runs, name)])
    return runs


def read_obj(path):
    """Vertices (x, y) and triangles of a planar domain OBJ (domain_poincare.obj, domain_klein.obj)."""
    vertices, faces = [], []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if not parts:
                continue
            if parts[0] == "v":
                vertices.append((float(parts[1]), float(parts[2])))
            elif parts[0] == "f":
                faces.append([int(p.split("/")[0]) - 1 for p in parts[1:4]])
    return vertices, faces


def boundary_vertices(faces):
    count = {}
    for f in faces:
        for k in range(3):
            e = tuple(sorted((f[k], f[(k + 1) % 3])))
            count[e] = count.get(e, 0) + 1
    return sorted({v for e, n in count.items() if n == 1 for v in e})


def deep_point(vertices, faces, boundary):
    """The face centroid farthest from the boundary (Euclidean, in the disk)."""
    b = [vertices[v] for v in boundary[::max(1, len(boundary) // 400)]]
    best, best_d = None, -1
    for f in faces[::max(1, len(faces) // 600)]:
        c = tuple(sum(vertices[v][k] for v in f) / 3 for k in range(2))
        d = min(math.hypot(c[0] - p[0], c[1] - p[1]) for p in b)
        if d > best_d:
            best, best_d = c, d
    return best


def mobius_rotation_form(g, z):
    """structure.json's poincare form: z -> e^{i theta} (z - z0) / (1 - conj(z0) z)."""
    rot = complex(*g["poincare"]["rotation"])
    z0 = complex(*g["poincare"]["z0"])
    w = rot * (complex(*z) - z0) / (1 - z0.conjugate() * complex(*z))
    return (w.real, w.imag)


class Checks:
    def __init__(self):
        self.failures = []
        self.started = time.time()

    def check(self, ok, what):
        print(("ok    " if ok else "FAIL  ") + f"[{time.time() - self.started:5.1f} s] " + what, flush=True)
        if not ok:
            self.failures.append(what)


def dark(rgb, limit=150):
    return max(rgb) < limit


def brightness(rgb):
    return sum(rgb) / 3


def near_dark(shot, points, radius=2, limit=150):
    """Per point: whether a pixel within `radius` (a square) is dark."""
    offsets = [(dx, dy) for dx in range(-radius, radius + 1) for dy in range(-radius, radius + 1)]
    samples = shot.pixels([(x + dx, y + dy) for x, y in points for dx, dy in offsets])
    n = len(offsets)
    return [any(dark(samples[i * n + j], limit) for j in range(n)) for i in range(len(points))]


def browser_tests(runs, shots):
    sys.path.insert(0, HERE)
    from cdp import Browser

    c = Checks()
    browser = Browser(width=1400, height=900)
    try:
        started = time.time()
        # ---------------------------------------------------------------- genus 2
        g2 = os.path.join(runs, "genus2")
        structure = json.load(open(os.path.join(g2, "structure.json")))
        browser.open("file://" + os.path.join(g2, "viewer.html"))
        state = browser.evaluate("({error: erlangenViewer.error, webgl: erlangenViewer.webgl})")
        c.check(state["error"] is None and state["webgl"], f"genus 2: the page runs, WebGL2 on ({state})")
        rect = lambda id: browser.evaluate(f"(() => {{ const r = document.getElementById('{id}').getBoundingClientRect();"
                                           f" return [r.left, r.top, r.width, r.height]; }})()")
        sx, sy, sw, sh = rect("surface-canvas")
        dx, dy, dw, dh = rect("disk-canvas")
        shot = browser.screenshot(os.path.join(shots, "genus2.png"))
        surface = shot.region(sx, sy, sw, sh)
        c.check(surface["colours"] > 50 and 0.1 < surface["ink"] < 0.95,
                f"genus 2: the surface canvas shows a textured surface ({surface})")
        # The disk's frame as math.js's viewFrame documents it: the unit circle centred, radius 0.46 of the side.
        cx, cy, R = dx + dw / 2, dy + dh / 2, 0.46 * min(dw, dh)
        to_screen = lambda z: (cx + R * z[0], cy - R * z[1])
        circle = [(cx + R * math.cos(2 * math.pi * k / 24), cy - R * math.sin(2 * math.pi * k / 24)) for k in range(24)]
        hits = near_dark(shot, circle)
        c.check(all(hits), f"genus 2: the boundary circle is drawn at radius {R:.1f} px ({sum(hits)} of 24 samples)")
        outside = shot.pixels([(cx + 1.04 * R, cy), (cx, cy - 1.04 * R), (cx - 0.75 * R, cy + 0.75 * R)])
        c.check(all(brightness(p) > 230 for p in outside), f"genus 2: outside the circle is blank ({outside})")
        # The domain's sides where domain_poincare.obj puts them.
        vertices, faces = read_obj(os.path.join(g2, "domain_poincare.obj"))
        boundary = boundary_vertices(faces)
        sample = [vertices[v] for v in boundary[::max(1, len(boundary) // 40)]]
        hits = near_dark(shot, [to_screen(z) for z in sample])
        c.check(sum(hits) >= 0.95 * len(hits), f"genus 2: the domain's sides lie where domain_poincare.obj puts them "
                f"({sum(hits)} of {len(hits)} boundary vertices on a drawn line)")
        centre = deep_point(vertices, faces, boundary)
        inside = shot.pixels([to_screen(centre)])[0]
        c.check(brightness(inside) > 230, f"genus 2: the domain is light inside ({inside} at {centre})")

        # Click the tile of the generator a1: the image of a point deep inside the domain.
        a1 = next(g for g in structure["fuchsian_group"] if g["name"] == "a1")
        target = to_screen(mobius_rotation_form(a1, centre))
        browser.click(*target)
        word = browser.evaluate("document.getElementById('tile-word') && document.getElementById('tile-word').textContent")
        info = browser.evaluate("document.getElementById('tile-info').textContent")
        c.check(word == "a1", f"genus 2: a click on the tile of a1 at {tuple(round(t) for t in target)} shows its word ({word!r})")
        c.check("SU(1,1)" in info and "Klein" in info and "paired with" in info,
                "genus 2: the tile's SU(1,1) and Klein matrices and its paired sides are shown")
        clicked = browser.screenshot(os.path.join(shots, "genus2_click.png"))
        orange = sum(1 for p in clicked.pixels([to_screen(z) for z in sample]) if p[0] > 200 and 100 < p[1] < 180 and p[2] < 80)
        c.check(orange >= 2, f"genus 2: the paired sides are highlighted in the domain ({orange} boundary samples orange)")

        # Hover on the surface: its images are marked in the tiles.
        browser.move(sx + sw / 2, sy + sh / 2)
        probe = [(sx + sw / 2 + r * math.cos(a), sy + sh / 2 + r * math.sin(a)) for r in (0, 60, 120, 180) for a in (0, 1.6, 3.1, 4.7)]
        colours = shot.pixels(probe)
        on_surface = next((p for p, col in zip(probe, colours) if brightness(col) < 235), None)
        c.check(on_surface is not None, "genus 2: found a pixel of the surface to hover")
        if on_surface:
            browser.move(*on_surface)
            time.sleep(0.2)
            hover = browser.evaluate("erlangenViewer.disk.hover")
            c.check(hover is not None and math.hypot(*hover) < 1, f"genus 2: hovering the surface picks a disk point ({hover})")
            hovered = browser.screenshot(os.path.join(shots, "genus2_hover.png"))
            if hover:
                red = lambda p: p[0] > 180 and p[1] < 80 and p[2] < 80
                image = mobius_rotation_form(a1, hover)  # its image in the tile of a1 (structure.json's map)
                marks = hovered.pixels([to_screen(hover), to_screen(image), on_surface])
                c.check(red(marks[0]) and red(marks[1]), f"genus 2: the point is marked red in the domain and in the "
                        f"tile of a1 ({marks[:2]})")
                c.check(red(marks[2]), f"genus 2: and on the surface under the cursor ({marks[2]})")

        # A drag recentres the disk by a Möbius map: the picture changes, the circle stays.
        browser.evaluate("document.getElementById('reset-disk').click()")
        browser.move(dx + 5, dy + 5)
        before = browser.screenshot(os.path.join(shots, "genus2_before_drag.png"))
        browser.drag((cx, cy), (cx + 0.3 * R, cy - 0.1 * R), steps=4)
        after = browser.screenshot(os.path.join(shots, "genus2_after_drag.png"))
        changed = before.difference(after, dx, dy, dw, dh)
        c.check(changed > 0.1, f"genus 2: the drag changes the picture ({100 * changed:.0f}% of the disk's pixels)")
        hits = near_dark(after, circle)
        c.check(all(hits), "genus 2: after the drag the boundary circle is where it was")
        moved = browser.evaluate("erlangenViewer.diskToScreen([0, 0])")
        c.check(math.hypot(moved[0] - 0.3 * R - dw / 2, moved[1] + 0.1 * R - dh / 2) < 3,
                f"genus 2: the drag carried the domain's centre with the cursor ({moved})")

        # The Klein model: the sides where domain_klein.obj puts them (no tile selected: a click
        # outside the circle clears the selection).
        browser.evaluate("document.getElementById('reset-disk').click()")
        browser.click(dx + 4, dy + dh - 4)
        browser.evaluate("document.querySelector('input[value=klein]').click()")
        klein = browser.screenshot(os.path.join(shots, "genus2_klein.png"))
        kv, kf = read_obj(os.path.join(g2, "domain_klein.obj"))
        ksample = [kv[v] for v in boundary[::max(1, len(boundary) // 40)]]
        hits = near_dark(klein, [to_screen(z) for z in ksample])
        c.check(sum(hits) >= 0.95 * len(hits), f"genus 2, Klein: the sides where domain_klein.obj puts them ({sum(hits)} of {len(hits)})")
        browser.evaluate("document.querySelector('input[value=halfplane]').click()")
        half = browser.screenshot(os.path.join(shots, "genus2_halfplane.png"))
        axis_y = dy + dh - 0.06 * dh
        hits = near_dark(half, [(dx + dw * k / 10, axis_y) for k in range(1, 10)])
        region = half.region(dx, dy + 30, dw, dh - 60)
        c.check(all(hits) and region["colours"] > 20, f"genus 2, upper half-plane: the real axis and the tiles are drawn ({region})")
        browser.evaluate("document.querySelector('input[value=poincare]').click()")
        browser.evaluate("document.getElementById('geodesic').click()")
        browser.screenshot(os.path.join(shots, "genus2_geodesic.png"))
        print(f"      genus 2 page: {time.time() - started:.1f} s", flush=True)

        # ---------------------------------------------------------------- torus
        t = os.path.join(runs, "torus")
        structure = json.load(open(os.path.join(t, "structure.json")))
        browser.open("file://" + os.path.join(t, "viewer.html"))
        state = browser.evaluate("({error: erlangenViewer.error, webgl: erlangenViewer.webgl})")
        c.check(state["error"] is None and state["webgl"], f"torus: the page runs ({state})")
        shot = browser.screenshot(os.path.join(shots, "torus.png"))
        surface = shot.region(sx, sy, sw, sh)
        c.check(surface["colours"] > 50 and surface["ink"] > 0.1, f"torus: the surface canvas shows the textured torus ({surface})")
        cover = shot.region(dx, dy, dw, dh)
        c.check(cover["colours"] > 9 and cover["ink"] > 0.2, f"torus: the flat cover is drawn ({cover})")
        tau = structure["lattice"]["tau"]
        panel = browser.evaluate("document.getElementById('numbers').textContent")
        c.check(f"{tau[1]:.8g}"[:8] in panel, f"torus: the panel shows tau = {tau} ")
        vertices, faces = read_obj(os.path.join(t, "domain_flat.obj"))
        # domain_flat.obj carries the flat positions; the tile one period w1 over.
        w1 = structure["lattice"]["periods"][0]
        centre = deep_point(vertices, faces, boundary_vertices(faces))
        target = browser.evaluate(f"erlangenViewer.diskToScreen([{centre[0] + w1[0]}, {centre[1] + w1[1]}])")
        browser.click(dx + target[0], dy + target[1])
        word = browser.evaluate("document.getElementById('tile-word') && document.getElementById('tile-word').textContent")
        c.check(word == "1 w1 + 0 w2", f"torus: a click on the tile one period w1 over shows its translation ({word!r})")
        browser.screenshot(os.path.join(shots, "torus_click.png"))

        # ---------------------------------------------------------------- sphere
        s = os.path.join(runs, "sphere")
        browser.open("file://" + os.path.join(s, "viewer.html"))
        state = browser.evaluate("({error: erlangenViewer.error, webgl: erlangenViewer.webgl, charts: erlangenViewer.data.sphere.charts})")
        c.check(state["error"] is None and state["webgl"], "sphere: the page runs")
        shot = browser.screenshot(os.path.join(shots, "sphere.png"))
        surface = shot.region(sx, sy, sw, sh)
        c.check(surface["colours"] > 20 and surface["ink"] > 0.1, f"sphere: the sphere is drawn ({surface})")
        grid = [(dx + 10 + (dw - 20) * i / 40, dy + 30 + (0.42 * dh - 40) * j / 20) for i in range(41) for j in range(21)]
        colours = shot.pixels(grid)
        present = [ch["name"] for ch in state["charts"]
                   if any(max(abs(p[k] - ch["color"][k]) for k in range(3)) < 12 for p in colours)]
        c.check(len(present) == 6, f"sphere: the map shows the six cube charts in their colours ({present})")
        print(f"      all pages: {time.time() - started:.1f} s", flush=True)
    finally:
        browser.close()
    if c.failures:
        print(f"{len(c.failures)} checks failed", flush=True)
        return 1
    return 0


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("kind", choices=["node", "browser"])
    parser.add_argument("--erlangen", required=True)
    parser.add_argument("--work", required=True)
    args = parser.parse_args()
    if args.kind == "node" and not shutil.which("node"):
        print("node not found: skipped")
        return SKIP
    if args.kind == "browser":
        sys.path.insert(0, HERE)
        from cdp import find_chromium
        if not find_chromium():
            print("chromium not found: skipped")
            return SKIP
    work = os.path.join(args.work, args.kind)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    runs = make_runs(args.erlangen, work)
    if args.kind == "node":
        env = dict(os.environ, ERLANGEN_VIEWER_RUNS=runs)
        return subprocess.run(["node", "--test", os.path.join(HERE, "math.test.mjs")], env=env).returncode
    shots = os.path.join(work, "screenshots")
    os.makedirs(shots)
    print(f"screenshots: {shots}", flush=True)
    return browser_tests(runs, shots)


if __name__ == "__main__":
    sys.exit(main())
