#!/usr/bin/env python3
"""Render the pack in 3D with its bonds coloured and sized by force: docs/pack-3d.png.

Two panels side by side, each a slab through the middle of the cell, under the same strain (default: pure shear, `--load`): the
cemented bond network of the scenario and the same pack's uncemented contacts. Bond colour
and width follow f_n/<|f_n|> (red compression, blue tension, both on the same scale in the
two panels: each relative to its own mean force); grains are drawn small and translucent.

The files come from the current build: `cempack solve --bond-forces LOAD --export-3d
X.data` (and `--bond-forces-of uncemented`), read with OVITO's Python module and rendered
with its software Tachyon renderer (no GPU; OVITO may need Debian's mesa-vulkan-drivers).

Usage:
  scripts/render-pack.py [--bin target/release/cempack] [--out docs/pack-3d.png]
                         [--load shear] [--size 900] [-- extra cempack solve flags]
Requires: pip install ovito.
"""

import argparse
import os
import subprocess
import sys
import tempfile

# Thickness of the rendered slab, in grain radii.
SLAB_RADII = 8.0


def export(binary, load, which, path, extra):
    cmd = [binary, "solve", "--bond-forces", load, "--bond-forces-of", which,
           "--export-3d", path, *extra]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)


def dump_columns(path):
    with open(path) as f:
        for line in f:
            if line.startswith("ITEM: ENTRIES"):
                return line.split()[2:]
    raise SystemExit(f"{path}: no ITEM: ENTRIES line")


def pipeline_of(data_path):
    import numpy as np
    from ovito.io import import_file
    from ovito.modifiers import LoadTrajectoryModifier, SliceModifier

    pipeline = import_file(data_path)
    bonds_path = data_path[: -len(".data")] + ".bonds"
    names = {"index": None, "batom1": "Particle Identifiers.1",
             "batom2": "Particle Identifiers.2", "btype": "Bond Type"}
    mod = LoadTrajectoryModifier()
    mod.source.load(bonds_path, columns=[names.get(c, c) for c in dump_columns(bonds_path)])
    pipeline.modifiers.append(mod)

    def style(frame, data):
        p, b = data.particles_, data.particles_.bonds_
        radius = float(np.mean(p["Radius"]))
        f = np.asarray(b["f_n"])
        x = f / np.mean(np.abs(f))
        # Diverging colours on |x| up to 3 <|f|>: light grey at 0, red compression, blue tension.
        t = np.clip(np.abs(x) / 2.5, 0.0, 1.0)[:, None]
        grey = np.array([0.85, 0.85, 0.85])
        red, blue = np.array([0.75, 0.05, 0.05]), np.array([0.05, 0.2, 0.8])
        end = np.where((x >= 0)[:, None], red, blue)
        b.create_property("Color", data=(1 - t) * grey + t * end)
        b.create_property("Width", data=radius * (0.04 + 0.5 * np.clip(np.abs(x), 0, 4) / 4))
        p.create_property("Transparency", data=np.full(p.count, 0.75))
        p.create_property("Radius", data=np.full(p.count, 0.3 * radius))
        kept = np.asarray(p["Particle Type"]) == 1
        p.create_property("Color", data=np.where(kept[:, None], [0.55, 0.55, 0.6], [0.9, 0.8, 0.3]))

    pipeline.modifiers.append(style)
    # A slab through the middle of the cell, perpendicular to z: the force chains in depth
    # would hide each other.
    cell = pipeline.source.data.cell
    length = float(cell[2][2])
    radius = float(np.mean(pipeline.source.data.particles["Radius"]))
    pipeline.modifiers.append(SliceModifier(normal=(0, 0, 1), distance=cell[2][3] + length / 2,
                                            slab_width=SLAB_RADII * radius))
    return pipeline


def render(data_path, png, size):
    from ovito.vis import TachyonRenderer, Viewport

    pipeline = pipeline_of(data_path)
    pipeline.add_to_scene()
    vp = Viewport(type=Viewport.Type.Perspective, camera_dir=(-0.25, -0.45, -1.0))
    vp.zoom_all()
    vp.render_image(size=(size, size), filename=png, background=(1, 1, 1),
                    renderer=TachyonRenderer(ambient_occlusion=False, shadows=False,
                                             antialiasing_samples=4))
    pipeline.remove_from_scene()


def compose(panels, titles, footer, out):
    from PySide6.QtCore import QRect, Qt
    from PySide6.QtGui import QColor, QFont, QGuiApplication, QImage, QPainter

    QGuiApplication.instance() or QGuiApplication(["render-pack"])
    images = [QImage(p) for p in panels]
    w, h = images[0].width(), images[0].height()
    head, foot = w // 12, w // 7
    canvas = QImage(w * len(images), h + head + foot, QImage.Format_RGB32)
    canvas.fill(QColor("white"))
    painter = QPainter(canvas)
    font = QFont()
    font.setPixelSize(max(12, w // 28))
    painter.setFont(font)
    for k, (img, title) in enumerate(zip(images, titles)):
        painter.drawImage(k * w, head, img)
        painter.drawText(QRect(k * w, 0, w, head), Qt.AlignCenter, title)
    font.setPixelSize(max(10, w // 42))
    painter.setFont(font)
    painter.drawText(QRect(0, h + head, w * len(images), foot), Qt.AlignCenter | Qt.TextWordWrap, footer)
    painter.end()
    if not canvas.save(out):
        raise SystemExit(f"cannot write {out}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", default=os.environ.get("CEMPACK_BIN", "target/release/cempack"))
    ap.add_argument("--out", default="docs/pack-3d.png")
    ap.add_argument("--load", default="shear")
    ap.add_argument("--size", type=int, default=900)
    ap.add_argument("extra", nargs="*", help="extra flags for cempack solve (after --)")
    a = ap.parse_args()
    try:
        import ovito  # noqa: F401
    except ImportError as e:
        sys.exit(f"render-pack: OVITO's Python module is needed (pip install ovito): {e}")
    with tempfile.TemporaryDirectory() as tmp:
        panels = []
        for which in ["cemented", "uncemented"]:
            data = os.path.join(tmp, f"{which}.data")
            export(a.bin, a.load, which, data, a.extra)
            png = os.path.join(tmp, f"{which}.png")
            render(data, png, a.size)
            panels.append(png)
        flags = " ".join(a.extra) or "default scenario (embedded pack, bridging a/R = 0.2, h0 = 0.01 d)"
        compose(
            panels,
            [f"cemented bonds under {a.load}", f"uncemented contacts under {a.load}"],
            f"cempack solve --bond-forces {a.load}: {flags}. Bond colour and width: f_n / <|f_n|> of each "
            "network (red compression, blue tension, grey near 0; saturated at 2.5). A slab "
            f"{SLAB_RADII:g} R thick through the middle of the periodic cell; yellow grains are off the network.",
            a.out,
        )
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
