#!/usr/bin/env python3
"""Writes samples/tracks/shoulder-circuit.csv: a synthetic orientation track for the irregular sample's joint.

The limb (rest direction (0.5, 0.8660254038, 0), samples/irregular-shoulder.json) sweeps once around the
constraint's centre Y at 70 degrees from it, wobbling 15 degrees in and out three times, while it twists about
itself by up to 40 degrees. The boundary lies 40 to 100 degrees from the centre (widest towards +X), so the limb
leaves the valid region on the -X side and comes back in. 240 frames, 30 per second. Orientation of a frame:
swing * twist (docs/conventions.md), the swing the minimal rotation from the rest direction to the endpoint.

Run from the repository root: python3 scripts/sample-track.py
"""
import math

FRAMES, FPS = 240, 30
AXIS = (0.5, 0.8660254038, 0.0)


def normalize(v):
    n = math.sqrt(sum(c * c for c in v))
    return tuple(c / n for c in v)


def multiply(p, q):
    pw, px, py, pz = p
    qw, qx, qy, qz = q
    return (pw * qw - px * qx - py * qy - pz * qz,
            pw * qx + px * qw + py * qz - pz * qy,
            pw * qy - px * qz + py * qw + pz * qx,
            pw * qz + px * qy - py * qx + pz * qw)


def between(a, b):
    """The minimal rotation taking the unit vector a to b (they are never antipodal here)."""
    cross = (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
    return normalize((1 + sum(x * y for x, y in zip(a, b)),) + cross)


def axis_angle(axis, angle):
    s = math.sin(angle / 2)
    return (math.cos(angle / 2), axis[0] * s, axis[1] * s, axis[2] * s)


def main():
    a = normalize(AXIS)
    rows = ["frame,time_s,w,x,y,z"]
    for f in range(FRAMES):
        t = f / FRAMES
        theta = math.radians(70 + 15 * math.sin(2 * math.pi * 3 * t))
        phi = 2 * math.pi * t
        u = (math.sin(theta) * math.cos(phi), math.cos(theta), math.sin(theta) * math.sin(phi))
        twist = math.radians(40 * math.sin(2 * math.pi * 2 * t))
        q = normalize(multiply(between(a, u), axis_angle(a, twist)))
        rows.append("%d,%s,%s" % (f, repr(round(f / FPS, 6)), ",".join(repr(c) for c in q)))
    with open("samples/tracks/shoulder-circuit.csv", "w", newline="\n") as out:
        out.write("\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
