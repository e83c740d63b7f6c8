"""Pictures of the simulated cell (TinyRenderer, no display needed).

:func:`write_png` writes the camera's picture as a PNG file (what
:meth:`SimCell.snapshot` does, without matplotlib); :func:`labelled_snapshot`
renders the same picture, then names the devices (feeders, fixture and jig, positioning device, tool
places, tools, the part, the robot) at their projected positions and can
ring a provoked object in red, drawn with matplotlib.
"""
from __future__ import annotations

import struct
import zlib
from pathlib import Path

import numpy as np

from kb.fileio import replace_file, save_figure

from .bullet import p

__all__ = ["labelled_snapshot", "project", "write_png", "camera_image"]

EYE, TARGET, UP, FOV = (1.25, -0.9, 0.9), (0.25, 0.05, 0.15), (0, 0, 1), 50


def _matrices(sim, width: int, height: int):
    view = sim._p(p.computeViewMatrix, cameraEyePosition=EYE, cameraTargetPosition=TARGET, cameraUpVector=UP)
    proj = sim._p(p.computeProjectionMatrixFOV, fov=FOV, aspect=width / height, nearVal=0.05, farVal=5.0)
    return view, proj


def camera_image(sim, width: int, height: int):
    """The camera's view and projection matrices and its RGB picture (height, width, 3) of ``sim``."""
    view, proj = _matrices(sim, width, height)
    img = sim._p(p.getCameraImage, width, height, view, proj, renderer=p.ER_TINY_RENDERER)
    rgb = np.reshape(np.asarray(img[2], dtype=np.uint8), (height, width, 4))[:, :, :3]
    return view, proj, rgb


def write_png(sim, path, width: int = 640, height: int = 480) -> None:
    """Write the camera's picture of ``sim`` to ``path`` as a PNG file (zlib, no image library)."""
    _, _, rgb = camera_image(sim, width, height)
    raw = b"".join(b"\x00" + rgb[r].tobytes() for r in range(height))

    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b"")
    replace_file(path, png)


def project(point, view, proj, width: int, height: int) -> tuple[float, float] | None:
    """Pixel (x, y) of a world point, or None behind the camera."""
    v = np.asarray(view, dtype=float).reshape(4, 4, order="F")
    pr = np.asarray(proj, dtype=float).reshape(4, 4, order="F")
    clip = pr @ v @ np.array([*point, 1.0])
    if clip[3] <= 0:
        return None
    ndc = clip[:3] / clip[3]
    return (ndc[0] + 1) / 2 * width, (1 - ndc[1]) / 2 * height


def _label_points(sim) -> dict[str, tuple[float, float, float]]:
    """Where to write each device's name: the top of its body."""
    out: dict[str, tuple[float, float, float]] = {}
    obstacle_bodies = {ob.body for ob in sim.obstacles}
    for body, name in sim.names.items():
        if body in obstacle_bodies or body == sim.robot or name in out:
            continue
        lo, hi = sim._p(p.getAABB, body)
        out[name] = ((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, hi[2])
    lo, hi = sim._p(p.getAABB, sim.robot, 0)
    out["robot (scara-1)"] = ((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, hi[2])
    return out


def labelled_snapshot(sim, png: str | Path, width: int = 640, height: int = 480, *, labels: bool = True,
                      highlight: bool = True, title: str = "") -> list[str]:
    """Write the picture; returns the names it labelled (the provoked object's first, when ringed)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    view, proj, rgb = camera_image(sim, width, height)
    dpi = 100
    fig = plt.figure(figsize=(width / dpi, height / dpi), dpi=dpi)
    ax = fig.add_axes((0, 0, 1, 1))
    ax.imshow(rgb)
    ax.set_axis_off()
    named: list[str] = []
    ob = getattr(sim, "active_obstacle", None)
    if highlight and ob is not None:
        pos, _ = sim._p(p.getBasePositionAndOrientation, ob.body)
        xy = project(pos, view, proj, width, height)
        if xy is not None:
            r = max(12.0, 2.2 * ob.half * width)
            ax.add_patch(plt.Circle(xy, r, fill=False, color="red", lw=2))
            ax.annotate(f"provoked: {ob.size} object", xy, xytext=(xy[0] - r - 40, xy[1] + r + 40),
                        color="red", fontsize=8, weight="bold", ha="right",
                        bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="red", alpha=0.85),
                        arrowprops=dict(arrowstyle="-", color="red", lw=1))
            named.append("provoked object")
    taken: list[tuple[float, float, float, float]] = []  # label boxes placed so far (pixels)
    if named:
        taken.append((xy[0] - r - 160, xy[1] + r + 32, xy[0] - r - 40, xy[1] + r + 48))

    def free(box) -> bool:
        return all(box[2] < t[0] or box[0] > t[2] or box[3] < t[1] or box[1] > t[3] for t in taken)

    if labels:
        points = {n: project(pt, view, proj, width, height) for n, pt in _label_points(sim).items()}
        for name, xy in sorted(((n, q) for n, q in points.items() if q is not None), key=lambda kv: kv[1][1]):
            if not (0 <= xy[0] < width and 0 <= xy[1] < height):
                continue
            w, h = 5.2 * len(name) + 6, 12
            for dx, dy in ((0, -16), (0, 14), (w / 2 + 14, 0), (-w / 2 - 14, 0), (0, -30), (0, 28),
                           (w / 2 + 14, -18), (-w / 2 - 14, -18), (w / 2 + 14, 18), (-w / 2 - 14, 18)):
                box = (xy[0] + dx - w / 2, xy[1] + dy - h / 2, xy[0] + dx + w / 2, xy[1] + dy + h / 2)
                if free(box):
                    break
            taken.append(box)
            ax.annotate(name, xy, xytext=(xy[0] + dx, xy[1] + dy), textcoords="data", ha="center", va="center",
                        fontsize=6.5, bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="0.4", alpha=0.85),
                        arrowprops=dict(arrowstyle="-", color="0.3", lw=0.6))
            named.append(name)
    if title:
        ax.text(6, 14, title, fontsize=8, color="black",
                bbox=dict(boxstyle="round,pad=0.2", fc="white", ec="none", alpha=0.8))
    out = Path(png)
    out.parent.mkdir(parents=True, exist_ok=True)
    save_figure(fig, out, dpi=dpi)
    plt.close(fig)
    return named
