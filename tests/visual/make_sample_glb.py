#!/usr/bin/python3
"""Writes a sample glTF 2.0 binary (GLB) in the layout `odyn animate` writes.

    make_sample_glb.py OUT.glb [--variant car|empty|no-anim|bad-accessor|bad-bounds|white|reversed]

Standard library only. The default `car` is the development sample: a chassis
box 4 x 1.8 x 0.5 m whose centre is at z = 0.6 (with a small sphere, a "driver's
head", as a second primitive of the chassis mesh so that multi-primitive meshes
and baked shape offsets get exercised), and four wheel cylinders (radius 0.3,
width 0.2, axis along y) at (+-1.3, +-0.8, 0.3). Everything moves along +x at
10 m/s for 2 s (50 frames), the wheels spin at v/r about +y, the chassis rolls.

The other variants exist to prove that the checks fail:
  empty         a valid glTF with no node, no mesh and no animation
  no-anim       the car without its animation
  bad-accessor  the chassis' POSITION accessor claims more vertices than its
                bufferView holds (a validator error)
  bad-bounds    the chassis box's POSITION min/max claim half its size (a
                validator error; three.js, which takes a mesh's bounds from
                min/max, then draws the chassis outside the scene's box)
  white         the car with white emissive materials: renders white on white
  reversed      the car with every triangle's winding flipped (faces culled)

Layout (the contract with the C++ writer, see tests/visual/README.md):
  * GLB header, JSON chunk (padded with spaces), BIN chunk (padded with zeros),
    every chunk and every bufferView 4-byte aligned, little endian.
  * scene 0 -> node 0 "odyn_world", rotation [-0.70710678, 0, 0, 0.70710678]
    (odyn is Z-up with x forward; glTF is Y-up), children = one node per body.
  * A body node has the body's name, a mesh, and its pose at t = 0 as
    translation/rotation (so viewers without animation support show frame 0).
  * A mesh has one primitive per shape, vertices in body coordinates, flat
    shaded: POSITION (min/max) and NORMAL float VEC3, uint32 indices, mode 4,
    counter-clockwise front faces; one material per primitive.
  * One animation "run": one time accessor shared by all samplers, and per body
    a translation (VEC3) and a rotation (VEC4, x y z w, unit) LINEAR sampler.
"""
import argparse
import json
import math
import struct
import sys

FLOAT = 5126
UINT32 = 5125
ARRAY_BUFFER = 34962
ELEMENT_ARRAY_BUFFER = 34963


# ---------------------------------------------------------------- geometry
def _sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _unit(v):
    n = math.sqrt(v[0] ** 2 + v[1] ** 2 + v[2] ** 2)
    return (v[0] / n, v[1] / n, v[2] / n)


class FlatMesh:
    """Flat-shaded triangle soup: every polygon gets its own vertices, so that
    the normal of each vertex is the normal of its face."""

    def __init__(self):
        self.positions = []
        self.normals = []
        self.indices = []

    def polygon(self, pts):
        """A planar convex polygon, counter-clockwise seen from outside."""
        normal = _unit(_cross(_sub(pts[1], pts[0]), _sub(pts[2], pts[0])))
        base = len(self.positions)
        for p in pts:
            self.positions.append(p)
            self.normals.append(normal)
        for k in range(1, len(pts) - 1):
            self.indices += [base, base + k, base + k + 1]

    def reverse_winding(self):
        for k in range(0, len(self.indices), 3):
            self.indices[k + 1], self.indices[k + 2] = self.indices[k + 2], self.indices[k + 1]


def box(size, offset):
    hx, hy, hz = size[0] / 2, size[1] / 2, size[2] / 2
    ox, oy, oz = offset
    m = FlatMesh()
    corner = lambda sx, sy, sz: (ox + sx * hx, oy + sy * hy, oz + sz * hz)
    # Each face: counter-clockwise seen from outside (right-handed, normal out).
    m.polygon([corner(1, -1, -1), corner(1, 1, -1), corner(1, 1, 1), corner(1, -1, 1)])      # +x
    m.polygon([corner(-1, 1, -1), corner(-1, -1, -1), corner(-1, -1, 1), corner(-1, 1, 1)])  # -x
    m.polygon([corner(1, 1, -1), corner(-1, 1, -1), corner(-1, 1, 1), corner(1, 1, 1)])      # +y
    m.polygon([corner(-1, -1, -1), corner(1, -1, -1), corner(1, -1, 1), corner(-1, -1, 1)])  # -y
    m.polygon([corner(-1, -1, 1), corner(1, -1, 1), corner(1, 1, 1), corner(-1, 1, 1)])      # +z
    m.polygon([corner(-1, 1, -1), corner(1, 1, -1), corner(1, -1, -1), corner(-1, -1, -1)])  # -z
    return m


def cylinder_y(radius, width, offset, segments=24):
    """A cylinder whose axis is the body's y axis."""
    ox, oy, oz = offset
    h = width / 2
    ring = [(ox + radius * math.cos(2 * math.pi * k / segments), oz + radius * math.sin(2 * math.pi * k / segments))
            for k in range(segments)]
    m = FlatMesh()
    for k in range(segments):
        (x0, z0), (x1, z1) = ring[k], ring[(k + 1) % segments]
        # Going from angle k to k+1 turns from +x towards +z, i.e. about -y:
        # seen from outside, (y=+h, k) (y=+h, k+1) (y=-h, k+1) is counter-clockwise.
        m.polygon([(x0, oy + h, z0), (x1, oy + h, z1), (x1, oy - h, z1), (x0, oy - h, z0)])
    # Cap at +y: seen from +y, x to z turns clockwise, so walk the ring backwards.
    m.polygon([(x, oy + h, z) for (x, z) in reversed(ring)])
    m.polygon([(x, oy - h, z) for (x, z) in ring])
    return m


def sphere(radius, offset, stacks=8, slices=12):
    ox, oy, oz = offset
    pt = lambda i, j: (ox + radius * math.sin(math.pi * i / stacks) * math.cos(2 * math.pi * j / slices),
                       oy + radius * math.sin(math.pi * i / stacks) * math.sin(2 * math.pi * j / slices),
                       oz + radius * math.cos(math.pi * i / stacks))
    m = FlatMesh()
    for i in range(stacks):
        for j in range(slices):
            a, b, c, d = pt(i, j), pt(i + 1, j), pt(i + 1, j + 1), pt(i, j + 1)
            # At the poles two corners coincide: emit only the real triangle.
            if i == 0:
                m.polygon([a, b, c])
            elif i == stacks - 1:
                m.polygon([a, b, d])
            else:
                m.polygon([a, b, c, d])
    return m


# ---------------------------------------------------------------- rotations
def quat_axis_angle(axis, angle):
    s = math.sin(angle / 2)
    return (axis[0] * s, axis[1] * s, axis[2] * s, math.cos(angle / 2))


def quat_unit32(q):
    """Normalize so that the float32 values stay unit within the validator's tolerance."""
    n = math.sqrt(sum(c * c for c in q))
    return tuple(c / n for c in q)


# ---------------------------------------------------------------- GLB writer
class GlbBuilder:
    def __init__(self):
        self.bin = bytearray()
        self.buffer_views = []
        self.accessors = []

    def _view(self, data, target=None):
        while len(self.bin) % 4:
            self.bin.append(0)
        view = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if target is not None:
            view["target"] = target
        self.bin += data
        self.buffer_views.append(view)
        return len(self.buffer_views) - 1

    def floats(self, rows, type_name, target=None, min_max=False):
        width = len(rows[0])
        data = struct.pack("<%df" % (len(rows) * width), *[c for r in rows for c in r])
        acc = {"bufferView": self._view(data, target), "componentType": FLOAT,
               "count": len(rows), "type": type_name}
        if min_max:
            # min/max of the float32 values, as the validator compares them exactly.
            f32 = lambda x: struct.unpack("<f", struct.pack("<f", x))[0]
            acc["min"] = [min(f32(r[k]) for r in rows) for k in range(width)]
            acc["max"] = [max(f32(r[k]) for r in rows) for k in range(width)]
        self.accessors.append(acc)
        return len(self.accessors) - 1

    def indices(self, idx):
        data = struct.pack("<%dI" % len(idx), *idx)
        self.accessors.append({"bufferView": self._view(data, ELEMENT_ARRAY_BUFFER),
                               "componentType": UINT32, "count": len(idx), "type": "SCALAR"})
        return len(self.accessors) - 1

    def glb(self, doc):
        while len(self.bin) % 4:
            self.bin.append(0)
        if self.bin:  # glTF forbids empty arrays and zero-length buffers
            doc["buffers"] = [{"byteLength": len(self.bin)}]
            doc["bufferViews"] = self.buffer_views
            doc["accessors"] = self.accessors
        js = json.dumps(doc, separators=(",", ":")).encode("utf-8")
        js += b" " * (-len(js) % 4)
        chunks = struct.pack("<II", len(js), 0x4E4F534A) + js
        if self.bin:
            chunks += struct.pack("<II", len(self.bin), 0x004E4942) + bytes(self.bin)
        return struct.pack("<III", 0x46546C67, 2, 12 + len(chunks)) + chunks


# ---------------------------------------------------------------- the sample
def car_bodies(variant):
    """(name, [(FlatMesh, rgba)], pose(t) -> (translation, quaternion))."""
    speed, r_wheel = 10.0, 0.3
    chassis_z = 0.6

    def chassis_pose(t):
        roll = 0.05 * math.sin(2 * math.pi * t)  # a gentle roll, one period per second
        return (speed * t, 0.0, chassis_z), quat_axis_angle((1, 0, 0), roll)

    def wheel_pose(x0, y0):
        return lambda t: ((x0 + speed * t, y0, r_wheel),
                          quat_axis_angle((0, 1, 0), speed / r_wheel * t))  # rolling: omega = v/r about +y

    red, grey, skin = [0.8, 0.1, 0.08, 1.0], [0.08, 0.08, 0.09, 1.0], [0.9, 0.7, 0.2, 1.0]
    bodies = [("chassis", [(box((4.0, 1.8, 0.5), (0, 0, 0)), red),
                           (sphere(0.2, (-0.3, 0.35, 0.45)), skin)], chassis_pose)]
    for name, x0, y0 in (("wheel_fl", 1.3, 0.8), ("wheel_fr", 1.3, -0.8),
                         ("wheel_rl", -1.3, 0.8), ("wheel_rr", -1.3, -0.8)):
        bodies.append((name, [(cylinder_y(r_wheel, 0.2, (0, 0, 0)), grey)], wheel_pose(x0, y0)))
    if variant == "reversed":
        for _, shapes, _ in bodies:
            for mesh, _ in shapes:
                mesh.reverse_winding()
    return bodies


def build(variant):
    g = GlbBuilder()
    doc = {"asset": {"version": "2.0", "generator": "odyn make_sample_glb.py (%s)" % variant},
           "scene": 0, "scenes": [{"name": "odyn"}]}
    if variant == "empty":
        return g.glb(doc)

    world = {"name": "odyn_world", "rotation": [-0.70710678, 0.0, 0.0, 0.70710678], "children": []}
    nodes, meshes, materials = [world], [], []
    doc["scenes"][0]["nodes"] = [0]
    frames, duration = 50, 2.0
    times = [duration * k / (frames - 1) for k in range(frames)]
    bodies = car_bodies(variant)
    samplers, channels = [], []
    time_acc = None
    if variant != "no-anim":
        time_acc = g.floats([(t,) for t in times], "SCALAR", min_max=True)

    for name, shapes, pose in bodies:
        prims = []
        for mesh, rgba in shapes:
            mat = {"name": "%s_%d" % (name, len(prims)),
                   "pbrMetallicRoughness": {"baseColorFactor": rgba, "metallicFactor": 0.0, "roughnessFactor": 0.8}}
            if variant == "white":
                mat["pbrMetallicRoughness"]["baseColorFactor"] = [1.0, 1.0, 1.0, 1.0]
                mat["emissiveFactor"] = [1.0, 1.0, 1.0]
            materials.append(mat)
            pos = g.floats(mesh.positions, "VEC3", ARRAY_BUFFER, min_max=True)
            nrm = g.floats(mesh.normals, "VEC3", ARRAY_BUFFER)
            idx = g.indices(mesh.indices)
            prims.append({"attributes": {"POSITION": pos, "NORMAL": nrm}, "indices": idx,
                          "material": len(materials) - 1, "mode": 4})
        if variant == "bad-accessor" and name == "chassis":
            g.accessors[prims[0]["attributes"]["POSITION"]]["count"] += 100
        if variant == "bad-bounds" and name == "chassis":
            acc = g.accessors[prims[0]["attributes"]["POSITION"]]
            acc["min"] = [c / 2 for c in acc["min"]]
            acc["max"] = [c / 2 for c in acc["max"]]
        meshes.append({"name": name, "primitives": prims})
        t0, q0 = pose(0.0)
        nodes.append({"name": name, "mesh": len(meshes) - 1,
                      "translation": list(t0), "rotation": list(quat_unit32(q0))})
        world["children"].append(len(nodes) - 1)
        if time_acc is None:
            continue
        poses = [pose(t) for t in times]
        tr = g.floats([p[0] for p in poses], "VEC3")
        rot = g.floats([quat_unit32(p[1]) for p in poses], "VEC4")
        for path, out in (("translation", tr), ("rotation", rot)):
            samplers.append({"input": time_acc, "output": out, "interpolation": "LINEAR"})
            channels.append({"sampler": len(samplers) - 1, "target": {"node": len(nodes) - 1, "path": path}})

    doc.update({"nodes": nodes, "meshes": meshes, "materials": materials})
    if samplers:
        doc["animations"] = [{"name": "run", "samplers": samplers, "channels": channels}]
    return g.glb(doc)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out")
    ap.add_argument("--variant", default="car",
                    choices=["car", "empty", "no-anim", "bad-accessor", "bad-bounds", "white", "reversed"])
    a = ap.parse_args()
    data = build(a.variant)
    with open(a.out, "wb") as f:
        f.write(data)
    print("make_sample_glb.py: wrote %s (%s, %d bytes)" % (a.out, a.variant, len(data)))


if __name__ == "__main__":
    sys.exit(main())
