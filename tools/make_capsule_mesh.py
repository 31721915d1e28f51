#!/usr/bin/env python3
"""Writes assets/mesh/capsule.obj: an Orion-like crew module in the STRUCTURAL frame.

Frame: origin at the heat-shield nose on the symmetry axis, +x along the axis toward the apex,
y and z complete a right-handed set (azimuth phi measured from +y toward +z: y = r cos phi,
z = r sin phi). Metres.

Shape (rounded from public Orion crew module fact sheets: 5.02 m diameter, about 3.3 m tall, a
57.5 deg backshell cone, i.e. the cone surface makes 32.5 deg with the symmetry axis):
  heat_shield       spherical cap, radius of curvature 6.0 m, out to the shoulder at r = 2.51 m
  backshell         a 0.10 m shoulder band at r = 2.51 m, then the 32.5 deg cone up to r = 1.05 m
  apex_side_marker  a stripe of backshell on the +z side (phi = 90 deg), so renders show the apex side
  forward_bay_cover the ring at the top edge of the cone plus the flat cover disc at its top
  tunnel_hatch      the docking tunnel / hatch cylinder on top, with its lid, up to x = 3.3 m
  attach_fittings   two small boxes near the top of the backshell on the -z side, at y = +-0.3 m
  rcs_pitch         two thruster pods near the top on the +z and -z sides
  rcs_yaw           two thruster pods near the top on the +y and -y sides

The hull (heat shield, backshell, marker, forward bay cover, tunnel) shares its seam rings, so it is
one closed surface; each box is closed by itself. Every triangle is wound counter-clockwise seen
from outside (checked below: the hull and every box enclose a positive volume and every face normal
points away from the axis or box centre). No normals: the importer generates them.

Python 3 standard library only. Run from anywhere: python3 tools/make_capsule_mesh.py
"""

import math
import os
import sys

# Dimensions, m (see the docstring for their source).
DIAMETER = 5.02
R_MAX = DIAMETER / 2.0               # shoulder radius
R_NOSE = 6.0                         # heat-shield radius of curvature
CONE_ANGLE_DEG = 32.5                # backshell surface angle to the axis (a "57.5 deg" cone)
SHOULDER_BAND = 0.10                 # axial length of the cylindrical shoulder band
R_TOP = 1.05                         # radius of the top edge of the cone (forward bay)
FBC_RING_HEIGHT = 0.06               # axial height of the forward bay cover edge ring
R_TUNNEL = 0.50                      # tunnel / hatch cylinder radius
X_TOP = 3.30                         # overall height: top of the tunnel lid

# Resolution: about 11k triangles.
N_AZ = 96                            # azimuth segments (3.75 deg each)
N_CAP = 24                           # rings on the heat shield
N_CONE = 32                          # rings on the cone

# Marker stripe: azimuth half-width and axial extent on the cone.
STRIPE_HALF_DEG = 7.5
STRIPE_X = (0.90, 2.10)

TAN_CONE = math.tan(math.radians(CONE_ANGLE_DEG))
X_SHOULDER = R_NOSE - math.sqrt(R_NOSE ** 2 - R_MAX ** 2)   # cap depth at r = R_MAX
X_CONE0 = X_SHOULDER + SHOULDER_BAND
X_CONE1 = X_CONE0 + (R_MAX - R_TOP) / TAN_CONE
X_FBC = X_CONE1 + FBC_RING_HEIGHT


def cone_radius(x):
    """Radius of the backshell cone at axial station x."""
    return R_MAX - TAN_CONE * (x - X_CONE0)


class Mesh:
    def __init__(self):
        self.vertices = []          # (x, y, z)
        self.groups = {}            # name -> list of (i, j, k), 0-based
        self.order = []

    def vertex(self, p):
        self.vertices.append(tuple(p))
        return len(self.vertices) - 1

    def tri(self, group, a, b, c):
        if group not in self.groups:
            self.groups[group] = []
            self.order.append(group)
        self.groups[group].append((a, b, c))


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def build_hull(mesh):
    """Surface of revolution along the profile from the nose to the tunnel lid centre.

    Returns the list of (triangle group assignment) done in place, and the hull's triangle groups.
    Quads between ring i (nearer the nose) and ring i+1, azimuth j and j+1, are split as
    (A, B, C), (A, C, D) with A = (i, j), B = (i, j+1), C = (i+1, j+1), D = (i+1, j): the normal
    d(phi) x d(profile) then points out of the body.
    """
    # Profile stations (x, r, zone of the segment that ends here).
    profile = [(0.0, 0.0, None)]
    theta_max = math.asin(R_MAX / R_NOSE)
    for i in range(1, N_CAP + 1):
        th = theta_max * i / N_CAP
        profile.append((R_NOSE * (1.0 - math.cos(th)), R_NOSE * math.sin(th), "heat_shield"))
    profile.append((X_CONE0, R_MAX, "backshell"))
    for i in range(1, N_CONE + 1):
        x = X_CONE0 + (X_CONE1 - X_CONE0) * i / N_CONE
        profile.append((x, cone_radius(x), "backshell"))
    profile.append((X_FBC, R_TOP, "forward_bay_cover"))
    profile.append((X_FBC, R_TUNNEL, "forward_bay_cover"))
    profile.append((X_TOP, R_TUNNEL, "tunnel_hatch"))
    profile.append((X_TOP, 0.0, "tunnel_hatch"))

    # Rings: a single vertex where r = 0 (nose, lid centre).
    rings = []
    for x, r, _ in profile:
        if r == 0.0:
            rings.append([mesh.vertex((x, 0.0, 0.0))] * N_AZ)
        else:
            ring = []
            for j in range(N_AZ):
                phi = 2.0 * math.pi * j / N_AZ
                ring.append(mesh.vertex((x, r * math.cos(phi), r * math.sin(phi))))
            rings.append(ring)

    for i in range(len(profile) - 1):
        zone = profile[i + 1][2]
        x_mid = 0.5 * (profile[i][0] + profile[i + 1][0])
        on_cone = zone == "backshell" and profile[i][0] >= X_CONE0 - 1e-12
        for j in range(N_AZ):
            jn = (j + 1) % N_AZ
            group = zone
            phi_mid = math.degrees(2.0 * math.pi * (j + 0.5) / N_AZ)
            if on_cone and STRIPE_X[0] <= x_mid <= STRIPE_X[1] and abs(phi_mid - 90.0) < STRIPE_HALF_DEG:
                group = "apex_side_marker"
            a, b = rings[i][j], rings[i][jn]
            c, d = rings[i + 1][jn], rings[i + 1][j]
            if a != b:
                mesh.tri(group, a, b, c)
            if c != d:
                mesh.tri(group, a, c, d)


def add_box(mesh, group, centre, axes, half):
    """Closed box: centre, three orthonormal axes, half extents; faces wound outward."""
    corners = []
    for sx in (-1, 1):
        for sy in (-1, 1):
            for sz in (-1, 1):
                p = [centre[k] + sx * half[0] * axes[0][k] + sy * half[1] * axes[1][k] + sz * half[2] * axes[2][k]
                     for k in range(3)]
                corners.append(mesh.vertex(p))

    def idx(sx, sy, sz):
        return corners[(sx > 0) * 4 + (sy > 0) * 2 + (sz > 0)]

    faces = []
    for axis in range(3):
        for s in (-1, 1):
            quad = []
            # The four corners of the face axis = s, in a cycle around it.
            for u, v in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                signs = [0, 0, 0]
                signs[axis] = s
                signs[(axis + 1) % 3] = u
                signs[(axis + 2) % 3] = v
                quad.append(idx(*signs))
            faces.append(quad)
    for q in faces:
        # Orient each face away from the box centre.
        p0, p1, p2 = (mesh.vertices[q[0]], mesh.vertices[q[1]], mesh.vertices[q[2]])
        n = cross(sub(p1, p0), sub(p2, p0))
        face_centre = [sum(mesh.vertices[v][k] for v in q) / 4.0 for k in range(3)]
        if dot(n, sub(face_centre, centre)) < 0.0:
            q = list(reversed(q))
        mesh.tri(group, q[0], q[1], q[2])
        mesh.tri(group, q[0], q[2], q[3])


def add_surface_box(mesh, group, x, phi_deg, along, across, height, embed=0.01):
    """A box sitting on the backshell cone at station x, azimuth phi: its base sinks `embed` metres
    into the shell so no gap shows; `along` runs up the slant, `across` around, `height` outward."""
    phi = math.radians(phi_deg)
    r = cone_radius(x)
    base = (x, r * math.cos(phi), r * math.sin(phi))
    c32, s32 = math.cos(math.radians(CONE_ANGLE_DEG)), math.sin(math.radians(CONE_ANGLE_DEG))
    radial = (0.0, math.cos(phi), math.sin(phi))
    slant = (c32, -s32 * radial[1], -s32 * radial[2])        # up the cone toward the apex
    normal = (s32, c32 * radial[1], c32 * radial[2])         # outward surface normal
    around = (0.0, -math.sin(phi), math.cos(phi))
    lift = 0.5 * height - embed
    centre = tuple(base[k] + lift * normal[k] for k in range(3))
    add_box(mesh, group, centre, (slant, around, normal), (0.5 * along, 0.5 * across, 0.5 * height))


def signed_volume(mesh, tris):
    vol = 0.0
    for a, b, c in tris:
        vol += dot(mesh.vertices[a], cross(mesh.vertices[b], mesh.vertices[c])) / 6.0
    return vol


def check(mesh):
    hull_groups = ["heat_shield", "backshell", "apex_side_marker", "forward_bay_cover", "tunnel_hatch"]
    hull = [t for g in hull_groups for t in mesh.groups[g]]
    # A closed hull: every edge used exactly twice, once in each direction.
    edges = {}
    for a, b, c in hull:
        for e in ((a, b), (b, c), (c, a)):
            edges[e] = edges.get(e, 0) + 1
    for (a, b), n in edges.items():
        if n != 1 or edges.get((b, a), 0) != 1:
            sys.exit("hull is not closed and consistently wound at edge %d-%d" % (a, b))
    # Enclosed volume (positive when outward wound) against a cap + band + cone frustum estimate.
    vol = signed_volume(mesh, hull)
    h = X_SHOULDER
    expect = (math.pi * h * h * (3.0 * R_NOSE - h) / 3.0 + math.pi * R_MAX ** 2 * SHOULDER_BAND
              + math.pi * (X_CONE1 - X_CONE0) * (R_MAX ** 2 + R_MAX * R_TOP + R_TOP ** 2) / 3.0
              + math.pi * R_TOP ** 2 * FBC_RING_HEIGHT + math.pi * R_TUNNEL ** 2 * (X_TOP - X_FBC))
    if not (0.97 * expect < vol < 1.0001 * expect):
        sys.exit("hull volume %.3f m^3 not close to %.3f m^3" % (vol, expect))
    # Every hull face points away from the axis or along +-x where the profile is flat.
    for a, b, c in hull:
        pa, pb, pc = mesh.vertices[a], mesh.vertices[b], mesh.vertices[c]
        n = cross(sub(pb, pa), sub(pc, pa))
        if dot(n, n) <= 0.0:
            sys.exit("degenerate hull triangle")
        cx = (pa[0] + pb[0] + pc[0]) / 3.0
        out = (0.0, (pa[1] + pb[1] + pc[1]) / 3.0, (pa[2] + pb[2] + pc[2]) / 3.0)
        if cx < X_SHOULDER:
            out = sub((cx, out[1], out[2]), (R_NOSE, 0.0, 0.0))   # sphere: away from its centre
        elif cx > X_CONE1 + 1e-9 and abs(n[0]) > 1e-9 * math.sqrt(dot(n, n)):
            out = (1.0, 0.0, 0.0)                                  # flat tops face +x
        if dot(n, out) <= 0.0:
            sys.exit("inward hull triangle at x = %.3f" % cx)
    # Every box closed and outward: 12 triangles each, positive volume.
    for g in ("attach_fittings", "rcs_pitch", "rcs_yaw"):
        tris = mesh.groups[g]
        for k in range(0, len(tris), 12):
            if signed_volume(mesh, tris[k:k + 12]) <= 0.0:
                sys.exit("inward box in %s" % g)
    return vol


def main():
    mesh = Mesh()
    build_hull(mesh)

    # Attach fittings: near the top of the backshell on the -z side, y = +-0.3 m.
    x_fit = 2.75
    r_fit = cone_radius(x_fit)
    for y in (0.3, -0.3):
        phi = math.degrees(math.atan2(-math.sqrt(r_fit ** 2 - y ** 2), y))
        add_surface_box(mesh, "attach_fittings", x_fit, phi, 0.15, 0.12, 0.10)
    # RCS pods near the top: pitch on +-z (phi 90, 270), yaw on +-y (phi 0, 180).
    x_rcs = 2.45
    for phi in (90.0, 270.0):
        add_surface_box(mesh, "rcs_pitch", x_rcs, phi, 0.30, 0.22, 0.12)
    for phi in (0.0, 180.0):
        add_surface_box(mesh, "rcs_yaw", x_rcs, phi, 0.30, 0.22, 0.12)

    vol = check(mesh)

    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    out_path = os.path.join(root, "assets", "mesh", "capsule.obj")
    os.makedirs(os.path.dirname(out_path), exist_ok=True)
    total = sum(len(t) for t in mesh.groups.values())
    with open(out_path, "w", encoding="ascii", newline="\n") as f:
        f.write("# chutesim Orion-like crew module, written by tools/make_capsule_mesh.py; do not edit.\n")
        f.write("# Structural frame: origin at the heat-shield nose, +x along the axis toward the apex, m.\n")
        f.write("# Diameter %.2f m, height %.2f m, heat-shield radius %.1f m, backshell %.1f deg to the axis.\n"
                % (DIAMETER, X_TOP, R_NOSE, CONE_ANGLE_DEG))
        f.write("# %d vertices, %d triangles, counter-clockwise seen from outside.\n" % (len(mesh.vertices), total))
        f.write("o capsule\n")
        for v in mesh.vertices:
            f.write("v %.6f %.6f %.6f\n" % v)
        for g in mesh.order:
            f.write("g %s\n" % g)
            for a, b, c in mesh.groups[g]:
                f.write("f %d %d %d\n" % (a + 1, b + 1, c + 1))

    print("wrote %s" % os.path.relpath(out_path, root))
    for g in mesh.order:
        print("  %-18s %6d triangles" % (g, len(mesh.groups[g])))
    print("  %-18s %6d triangles, %d vertices, hull volume %.2f m^3" % ("total", total, len(mesh.vertices), vol))
    print("  heat shield depth %.3f m, cone from x = %.3f to %.3f m, forward bay cover at x = %.3f m"
          % (X_SHOULDER, X_CONE0, X_CONE1, X_FBC))


if __name__ == "__main__":
    main()
