#!/usr/bin/python3
"""Writes models/icub/icub_upper_body.urdf and its visual meshes from the DH tables.

The tables are those of models/icub/README.md and core/kinematics/README.md (iKin, arms v2,
head v2; the iCub documentation's forward kinematics). Convention:
standard DH, link i = Rz(q_i + offset_i) · Tz(d_i) · Tx(a_i) · Rx(alpha_i).

How a DH chain becomes URDF joints: joint i rotates its child link L_i about z by q_i, and
its <origin> carries the constant part that precedes the rotation:
    origin_i = rest_{i-1} · Rz(offset_i),   rest_k = Tz(d_k) · Tx(a_k) · Rx(alpha_k)
so L_i = F_{i-1} · Rz(q_i + offset_i) and the DH frame F_i = L_i · rest_i. A URDF joint at
value q is therefore the DH link at angle q + offset (the robot's encoder value).
The torso yaw joint is shared by the eye and arm chains, whose link-2 rows differ: the chest
link follows the eye chain's row; the arms re-enter through Rz(offset_arm - offset_eye).

Geometry is described in the root frame at q = 0 (arms hanging down) and moved into each
link's frame, so shapes are easy to read and check. Run: /usr/bin/python3 tools/gen_icub_urdf.py
"""
import math
import os
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT_DIR = os.path.join(ROOT, "models", "icub")
MESH_DIR = os.path.join(OUT_DIR, "meshes")

D = math.radians

# (name, a, d, alpha_deg, offset_deg, min_deg, max_deg)
TORSO = [
    ("torso_pitch", 0.032, 0.0, 90, 0, -22, 84),
    ("torso_roll", 0.0, -0.0055, 90, -90, -39, 39),
]
TORSO_YAW_EYE = ("torso_yaw", 0.0, -0.2233, -90, -90, -59, 59)
ARM = {
    "r": [
        ("torso_yaw", -0.0233647, -0.1433, 90, -105, -59, 59),
        ("shoulder_pitch", 0.0, -0.10774, 90, -90, -95.5, 5),
        ("shoulder_roll", 0.0, 0.0, -90, -90, 0, 160.8),
        ("shoulder_yaw", -0.015, -0.15228, -90, -105, -37, 100),
        ("elbow", 0.015, 0.0, 90, 0, 5.5, 106),
        ("wrist_prosup", 0.0, -0.1413, 90, -90, -50, 50),
        ("wrist_pitch", 0.0, 0.0, 90, 90, -65, 10),
        ("wrist_yaw", 0.0625, 0.02598, 0, 180, -25, 25),
    ],
    "l": [
        ("torso_yaw", 0.0233647, -0.1433, -90, 105, -59, 59),
        ("shoulder_pitch", 0.0, 0.10774, -90, 90, -95.5, 5),
        ("shoulder_roll", 0.0, 0.0, 90, -90, 0, 160.8),
        ("shoulder_yaw", 0.015, 0.15228, -90, 75, -37, 100),
        ("elbow", -0.015, 0.0, 90, 0, 5.5, 106),
        ("wrist_prosup", 0.0, 0.1413, 90, -90, -50, 50),
        ("wrist_pitch", 0.0, 0.0, 90, 90, -65, 10),
        ("wrist_yaw", 0.0625, -0.02598, 0, 0, -25, 25),
    ],
}
HEAD = [
    ("neck_pitch", 0.0095, 0.0, 90, 90, -40, 30),
    ("neck_roll", 0.0, 0.0, -90, -90, -70, 60),
    ("neck_yaw", -0.0509, 0.08205, -90, 90, -55, 55),
    ("eyes_tilt", 0.0, None, -90, 0, -35, 15),  # d = +0.034 right eye / -0.034 left eye
    ("eye_pan", 0.0, 0.0, 90, -90, -50, 50),
]
EYE_D = {"r": 0.034, "l": -0.034}
# Base transform H0 of every iKin chain (rows as in the spec, no translation).
H0 = np.eye(4)
H0[:3, :3] = np.array([[0, -1, 0], [0, 0, -1], [1, 0, 0]], dtype=float)

VELOCITY_LIMIT = D(100.0)  # rad/s: the URDF's hard cap; the controller uses its own bounds
EFFORT_LIMIT = 40.0

ARM_LINKS = ["shoulder_1", "shoulder_2", "shoulder_3", "elbow_1", "forearm", "wrist_1", "hand"]
MASS = {
    "torso_1": 0.671, "torso_2": 0.426, "chest": 7.638, "neck_1": 0.126, "neck_2": 0.177,
    "head": 1.507, "shoulder_1": 0.115, "shoulder_2": 0.238, "shoulder_3": 0.359,
    "upper_arm": 0.745, "elbow_1": 0.268, "forearm": 0.635, "wrist_1": 0.036, "hand": 0.248,
    "eyes_tilt_link": 0.02, "l_eye": 0.01, "r_eye": 0.01,
}


def rotx(t):
    c, s = math.cos(t), math.sin(t)
    m = np.eye(4)
    m[1:3, 1:3] = [[c, -s], [s, c]]
    return m


def rotz(t):
    c, s = math.cos(t), math.sin(t)
    m = np.eye(4)
    m[:2, :2] = [[c, -s], [s, c]]
    return m


def trans(x, y, z):
    m = np.eye(4)
    m[:3, 3] = [x, y, z]
    return m


def rest(a, d, alpha_deg):
    return trans(0, 0, d) @ trans(a, 0, 0) @ rotx(D(alpha_deg))


def rpy_of(R):
    """URDF rpy (R = Rz(y) Ry(p) Rx(r)) of a rotation matrix."""
    sy = -R[2, 0]
    sy = max(-1.0, min(1.0, sy))
    p = math.asin(sy)
    if abs(abs(sy) - 1.0) < 1e-12:
        r = 0.0
        y = math.atan2(-R[0, 1], R[1, 1])
    else:
        r = math.atan2(R[2, 1], R[2, 2])
        y = math.atan2(R[1, 0], R[0, 0])
    return r, p, y


def fmt(x):
    if abs(x) < 1e-15:
        x = 0.0
    return repr(float(x))


def origin_xml(T):
    r, p, y = rpy_of(T[:3, :3])
    t = T[:3, 3]
    return '<origin xyz="%s %s %s" rpy="%s %s %s"/>' % (fmt(t[0]), fmt(t[1]), fmt(t[2]), fmt(r), fmt(p), fmt(y))


class Model:
    def __init__(self):
        self.links = []   # name
        self.joints = []  # dict
        self.X_RL0 = {"root_link": np.eye(4)}  # link poses at q = 0
        self.visuals = {}  # link -> list of (kind, params, rgba) in root frame at q=0
        self.collisions = {}

    def add_joint(self, name, parent, child, T, kind="revolute", lo=0.0, hi=0.0):
        self.joints.append(dict(name=name, parent=parent, child=child, T=T, kind=kind, lo=lo, hi=hi))
        self.links.append(child)
        self.X_RL0[child] = self.X_RL0[parent] @ T


def build():
    m = Model()
    m.links.append("root_link")
    # Torso: links 0, 1 (shared), 2 (eye row for the chest).
    prev_rest = H0
    parent = "root_link"
    for (name, a, d, al, off, lo, hi), child in zip(TORSO + [TORSO_YAW_EYE], ["torso_1", "torso_2", "chest"]):
        m.add_joint(name, parent, child, prev_rest @ rotz(D(off)), lo=D(lo), hi=D(hi))
        prev_rest = rest(a, d, al)
        parent = child
    chest_rest_eye = prev_rest
    eye_yaw_offset = TORSO_YAW_EYE[4]
    # Arms.
    frames = {}
    for side in ("l", "r"):
        rows = ARM[side]
        a, d, al, off = rows[0][1], rows[0][2], rows[0][3], rows[0][4]
        prev_rest = rotz(D(off - eye_yaw_offset)) @ rest(a, d, al)
        parent = "chest"
        for (jn, a, d, al, off, lo, hi), ln in zip(rows[1:], ARM_LINKS):
            if ln == "elbow_1":
                # l_upper_arm hangs on l_shoulder_3 with a fixed joint (as on the robot).
                m.add_joint(side + "_upper_arm_fixed_joint", parent, side + "_upper_arm", np.eye(4), kind="fixed")
                parent = side + "_upper_arm"
            m.add_joint(side + "_" + jn, parent, side + "_" + ln, prev_rest @ rotz(D(off)), lo=D(lo), hi=D(hi))
            if ln == "forearm":
                frames[side + "_forearm_skin"] = (side + "_forearm", rest(a, d, al))
            prev_rest = rest(a, d, al)
            parent = side + "_" + ln
        frames[side + "_hand_ee"] = (side + "_hand", prev_rest)
        frames[side + "_palm"] = (side + "_hand", prev_rest)
    # Head.
    prev_rest = chest_rest_eye
    parent = "chest"
    for (jn, a, d, al, off, lo, hi), ln in zip(HEAD[:4], ["neck_1", "neck_2", "head", "eyes_tilt_link"]):
        m.add_joint(jn, parent, ln, prev_rest @ rotz(D(off)), lo=D(lo), hi=D(hi))
        if jn != "eyes_tilt":
            prev_rest = rest(a, d, al)
        parent = ln
    tilt = HEAD[3]
    pan = HEAD[4]
    for side in ("l", "r"):
        T = rest(tilt[1], EYE_D[side], tilt[3]) @ rotz(D(pan[4]))
        m.add_joint(side + "_eye_pan", "eyes_tilt_link", side + "_eye", T, lo=D(pan[5]), hi=D(pan[6]))
        # iKin eye frame = L · rest_7; the camera frame re-orients it to OpenCV's convention
        # (+z optical axis forward = -x_R, +x image right = +y_R, +y image down = -z_R at q = 0).
        X_RF = m.X_RL0[side + "_eye"] @ rest(pan[1], pan[2], pan[3])
        R_RC = np.array([[0, 0, -1], [1, 0, 0], [0, -1, 0]], dtype=float)
        C = np.eye(4)
        C[:3, :3] = X_RF[:3, :3].T @ R_RC
        frames[side + "_eye_camera"] = (side + "_eye", rest(pan[1], pan[2], pan[3]) @ C)
    for fname in sorted(frames):
        parent, T = frames[fname]
        m.add_joint(fname + "_fixed_joint", parent, fname, T, kind="fixed")
    return m


# ---- geometry ---------------------------------------------------------------------------

def mesh_cylinder(p0, p1, r0, r1=None, n=24, semi=None):
    """Triangles of a (possibly elliptic, tapered) closed cylinder from p0 to p1 (root frame).
    semi: (ex, ey) unit vectors of the cross-section and semi-axes (ax, ay) replace r0/r1."""
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    axis = p1 - p0
    L = np.linalg.norm(axis)
    w = axis / L
    if semi is None:
        u = np.cross(w, [1, 0, 0] if abs(w[0]) < 0.9 else [0, 1, 0])
        u /= np.linalg.norm(u)
        v = np.cross(w, u)
        ax0 = ay0 = r0
        ax1 = ay1 = r1 if r1 is not None else r0
    else:
        (u, v), (ax0, ay0) = semi
        ax1, ay1 = ax0, ay0
    verts, norms, tris = [], [], []
    ring0, ring1 = [], []
    for k in range(n):
        t = 2 * math.pi * k / n
        c, s = math.cos(t), math.sin(t)
        d0 = ax0 * c * u + ay0 * s * v
        d1 = ax1 * c * u + ay1 * s * v
        nrm = (c / ax0) * u + (s / ay0) * v
        nrm /= np.linalg.norm(nrm)
        ring0.append(len(verts)); verts.append(p0 + d0); norms.append(nrm)
        ring1.append(len(verts)); verts.append(p1 + d1); norms.append(nrm)
    for k in range(n):
        k2 = (k + 1) % n
        tris.append((ring0[k], ring0[k2], ring1[k2]))
        tris.append((ring0[k], ring1[k2], ring1[k]))
    for cap, p, ax, ay, sign in ((0, p0, ax0, ay0, -1), (1, p1, ax1, ay1, 1)):
        centre = len(verts); verts.append(p); norms.append(sign * w)
        rim = []
        for k in range(n):
            t = 2 * math.pi * k / n
            rim.append(len(verts)); verts.append(p + ax * math.cos(t) * u + ay * math.sin(t) * v); norms.append(sign * w)
        for k in range(n):
            k2 = (k + 1) % n
            tris.append((centre, rim[k], rim[k2]) if sign > 0 else (centre, rim[k2], rim[k]))
    return verts, norms, tris


def mesh_ellipsoid(c, axes, R=np.eye(3), nu=24, nv=12):
    c = np.asarray(c, float)
    verts, norms, tris = [], [], []
    for i in range(nv + 1):
        th = math.pi * i / nv
        for j in range(nu):
            ph = 2 * math.pi * j / nu
            d = np.array([math.sin(th) * math.cos(ph), math.sin(th) * math.sin(ph), math.cos(th)])
            verts.append(c + R @ (d * axes))
            nrm = R @ (d / np.asarray(axes))
            norms.append(nrm / np.linalg.norm(nrm))
    for i in range(nv):
        for j in range(nu):
            a = i * nu + j
            b = i * nu + (j + 1) % nu
            a2, b2 = a + nu, b + nu
            tris.append((a, a2, b2))
            tris.append((a, b2, b))
    return verts, norms, tris


def mesh_box(lo, hi, R=np.eye(3), origin=np.zeros(3)):
    """Axis-aligned box [lo, hi] in a frame (R, origin) given in the root frame."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    verts, norms, tris = [], [], []
    for axis in range(3):
        for sgn in (-1, 1):
            n = np.zeros(3); n[axis] = sgn
            a1, a2 = [k for k in range(3) if k != axis]
            quad = []
            for s1, s2 in ((0, 0), (1, 0), (1, 1), (0, 1)):
                p = np.zeros(3)
                p[axis] = hi[axis] if sgn > 0 else lo[axis]
                p[a1] = hi[a1] if s1 else lo[a1]
                p[a2] = hi[a2] if s2 else lo[a2]
                quad.append(len(verts)); verts.append(origin + R @ p); norms.append(R @ n)
            # orient triangles outward
            v0, v1, v2 = (verts[quad[0]], verts[quad[1]], verts[quad[2]])
            if np.dot(np.cross(v1 - v0, v2 - v0), R @ n) > 0:
                tris += [(quad[0], quad[1], quad[2]), (quad[0], quad[2], quad[3])]
            else:
                tris += [(quad[0], quad[2], quad[1]), (quad[0], quad[3], quad[2])]
    return verts, norms, tris


def write_obj(path, parts, X_RL):
    """parts: list of (verts, norms, tris) in the root frame at q=0; written in link frame L."""
    X_LR = np.linalg.inv(X_RL)
    lines = ["# ppsbed iCub visual mesh, generated by tools/gen_icub_urdf.py (link frame, metres)"]
    vbase = 0
    vs, ns, fs = [], [], []
    for verts, norms, tris in parts:
        for p, n in zip(verts, norms):
            q = X_LR[:3, :3] @ p + X_LR[:3, 3]
            vs.append("v %.6f %.6f %.6f" % tuple(q))
            ns.append("vn %.6f %.6f %.6f" % tuple(X_LR[:3, :3] @ n))
        for t in tris:
            fs.append("f %d//%d %d//%d %d//%d" % tuple(x for i in t for x in (i + 1 + vbase, i + 1 + vbase)))
        vbase += len(verts)
    with open(path, "w") as f:
        f.write("\n".join(lines + vs + ns + fs) + "\n")


WHITE = (0.88, 0.88, 0.86, 1.0)
GREY = (0.35, 0.36, 0.38, 1.0)
DARK = (0.18, 0.18, 0.2, 1.0)


def seg_frame(p0, p1):
    """A frame whose z axis runs from p0 to p1, at their midpoint, and their distance."""
    p0, p1 = np.asarray(p0), np.asarray(p1)
    w = (p1 - p0) / np.linalg.norm(p1 - p0)
    u = np.cross(w, [1, 0, 0] if abs(w[0]) < 0.9 else [0, 1, 0]); u /= np.linalg.norm(u)
    v = np.cross(w, u)
    T = np.eye(4); T[:3, :3] = np.column_stack([u, v, w]); T[:3, 3] = (p0 + p1) / 2
    return T, np.linalg.norm(p1 - p0)


def add_cyl_col(col, link, p0, p1, r):
    """A collision cylinder of radius r from p0 to p1 (root frame at q = 0) for link."""
    T, L = seg_frame(p0, p1)
    col.setdefault(link, []).append(("cylinder", T, (r, L)))


def torso_and_head(P, vis, col):
    """The torso, neck, head and eyes: visual parts into vis, collision shapes into col."""
    # Torso / waist.
    vis["torso_1"] = (GREY, [mesh_cylinder([0, 0, -0.06], [0, 0, 0.04], 0.045)])
    vis["torso_2"] = (GREY, [mesh_cylinder([0.0, 0, 0.03], [0.0, 0, 0.06], 0.05)])
    add_cyl_col(col, "torso_1", [0, 0, -0.06], [0, 0, 0.04], 0.045)
    chest_c = np.array([0.005, 0.0, 0.125])
    vis["chest"] = (WHITE, [mesh_ellipsoid(chest_c, (0.065, 0.095, 0.095)),
                             mesh_cylinder([0.005, -0.085, 0.175], [0.005, 0.085, 0.175], 0.035)])
    Tc = np.eye(4); Tc[:3, 3] = chest_c
    col["chest"] = [("box", Tc, (0.13, 0.19, 0.19))]
    # Neck and head.
    neck0 = P["neck_1"]
    vis["neck_1"] = (DARK, [mesh_cylinder([neck0[0], 0, 0.215], [neck0[0], 0, 0.26], 0.018)])
    vis["neck_2"] = (DARK, [mesh_cylinder([neck0[0], 0, 0.25], [neck0[0], 0, 0.29], 0.015)])
    eye_x = P["l_eye_camera"][0]
    head_c = np.array([eye_x + 0.072, 0.0, 0.345])
    vis["head"] = (WHITE, [mesh_ellipsoid(head_c, (0.066, 0.07, 0.075))])
    Th = np.eye(4); Th[:3, 3] = head_c
    col["head"] = [("sphere", Th, (0.07,))]
    add_cyl_col(col, "neck_1", [neck0[0], 0, 0.215], [neck0[0], 0, 0.29], 0.018)
    for s in ("l", "r"):
        e = P[s + "_eye_camera"]
        # Eye ball as a short dark cylinder around the optical axis, behind the camera centre.
        vis[s + "_eye"] = (DARK, [mesh_cylinder(e + np.array([0.004, 0, 0]), e + np.array([0.014, 0, 0]), 0.013)])


def arms(m, P, vis, col):
    """Shoulder, upper arm, elbow, forearm and hand of both arms (hanging down at q = 0)."""
    for s in ("l", "r"):
        sy = 1 if s == "r" else -1
        sh = P[s + "_shoulder_2"]; el = P[s + "_elbow_1"]; wr = P[s + "_forearm_skin"]
        vis[s + "_shoulder_1"] = (DARK, [mesh_cylinder(sh + [0, -sy * 0.03, 0], sh + [0, -sy * 0.005, 0], 0.031)])
        vis[s + "_shoulder_2"] = (GREY, [mesh_ellipsoid(sh, (0.033, 0.033, 0.033))])
        vis[s + "_upper_arm"] = (WHITE, [mesh_cylinder(sh + [0, 0, -0.02], el + [0, 0, 0.015], 0.031, 0.027)])
        add_cyl_col(col, s + "_upper_arm", sh + [0, 0, -0.02], el + [0, 0, 0.015], 0.031)
        vis[s + "_elbow_1"] = (GREY, [mesh_ellipsoid(el, (0.03, 0.03, 0.03))])
        # Forearm cover: elliptic cylinder in the forearm_skin frame (axis along y, centre
        # line x = 0, z = 0.005, semi-axes 0.032 (x), 0.038 (z), y from ∓0.005 to ∓0.141).
        X = m.X_RL0[s + "_forearm_skin"]
        R = X[:3, :3]; o = X[:3, 3]
        ys = -1 if s == "l" else 1
        c0 = o + R @ np.array([0, ys * 0.005, 0.005]); c1 = o + R @ np.array([0, ys * 0.141, 0.005])
        ex, ez = R[:, 0], R[:, 2]
        vis[s + "_forearm"] = (WHITE, [mesh_cylinder(c0, c1, None, semi=((ex, ez), (0.032, 0.038)), n=32)])
        Tf = np.eye(4); Tf[:3, :3] = np.column_stack([ex, ez, np.cross(ex, ez)]); Tf[:3, 3] = (c0 + c1) / 2
        col[s + "_forearm"] = [("cylinder", Tf, (0.035, np.linalg.norm(c1 - c0)))]
        vis[s + "_wrist_1"] = (DARK, [mesh_ellipsoid(wr, (0.018, 0.018, 0.018))])
        # Hand in the palm frame: palm surface z = 0, normal +z (right) / -z (left).
        Xp = m.X_RL0[s + "_palm"]
        zs = 1 if s == "r" else -1
        lo = np.array([-0.0625, -0.0345, min(0, -zs * 0.022)]); hi = np.array([0.01, 0.0345, max(0, -zs * 0.022)])
        flo = np.array([0.01, -0.03, min(-zs * 0.004, -zs * 0.02)]); fhi = np.array([0.085, 0.03, max(-zs * 0.004, -zs * 0.02)])
        vis[s + "_hand"] = (GREY, [mesh_box(lo, hi, Xp[:3, :3], Xp[:3, 3]), mesh_box(flo, fhi, Xp[:3, :3], Xp[:3, 3])])
        Tb = Xp.copy(); Tb[:3, 3] = Xp[:3, 3] + Xp[:3, :3] @ ((lo + fhi) / 2 * [1, 1, 0] + [0, 0, (lo[2] + hi[2]) / 2])
        col[s + "_hand"] = [("box", Tb, (fhi[0] - lo[0], hi[1] - lo[1], 0.022))]



def inertial_xml(link, X_LR, col):
    """The link's <inertial> (None for a massless link): the inertia of a solid box around its
    first collision shape (or a 5 cm cube), at its centre."""
    key = link[2:] if link[:2] in ("l_", "r_") else link
    mass = MASS.get(key, 0.0)
    if mass <= 0:
        return None
    shapes = col.get(link, [])
    if shapes:
        kind, T, size = shapes[0]
        if kind == "box":
            dims = np.array(size)
        elif kind == "cylinder":
            dims = np.array([2 * size[0], 2 * size[0], size[1]])
        else:
            dims = np.array([2 * size[0]] * 3)
        X_LI = X_LR @ T
    else:
        dims = np.array([0.05, 0.05, 0.05]); X_LI = np.eye(4)
    Ixx = mass / 12 * (dims[1] ** 2 + dims[2] ** 2)
    Iyy = mass / 12 * (dims[0] ** 2 + dims[2] ** 2)
    Izz = mass / 12 * (dims[0] ** 2 + dims[1] ** 2)
    return ('    <inertial>%s<mass value="%s"/><inertia ixx="%s" ixy="0" ixz="0" iyy="%s" iyz="0" izz="%s"/></inertial>'
            % (origin_xml(X_LI), fmt(mass), fmt(Ixx), fmt(Iyy), fmt(Izz)))


def link_xml(link, m, vis, col, materials):
    """The lines of one <link>: inertial, visual (its OBJ written), collisions."""
    xml = ['  <link name="%s">' % link]
    X_LR = np.linalg.inv(m.X_RL0[link])
    inertial = inertial_xml(link, X_LR, col)
    if inertial is not None:
        xml.append(inertial)
    if link in vis:
        rgba, parts = vis[link]
        fname = "%s.obj" % link
        write_obj(os.path.join(MESH_DIR, fname), parts, m.X_RL0[link])
        mat = "ppsbed_%d_%d_%d" % tuple(int(round(c * 100)) for c in rgba[:3])
        materials[mat] = rgba
        xml.append('    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/%s"/></geometry>'
                   '<material name="%s"><color rgba="%s %s %s %s"/></material></visual>' % ((fname, mat) + tuple(fmt(c) for c in rgba)))
    for kind, T, size in col.get(link, []):
        X = X_LR @ T
        if kind == "box":
            g = '<box size="%s %s %s"/>' % tuple(fmt(v) for v in size)
        elif kind == "cylinder":
            g = '<cylinder radius="%s" length="%s"/>' % (fmt(size[0]), fmt(size[1]))
        else:
            g = '<sphere radius="%s"/>' % fmt(size[0])
        xml.append('    <collision>%s<geometry>%s</geometry></collision>' % (origin_xml(X), g))
    xml.append('  </link>')
    return xml


def joint_xml(j):
    """The lines of one <joint>."""
    xml = []
    xml.append('  <joint name="%s" type="%s">' % (j["name"], j["kind"]))
    xml.append('    <parent link="%s"/><child link="%s"/>' % (j["parent"], j["child"]))
    xml.append('    ' + origin_xml(j["T"]))
    if j["kind"] == "revolute":
        xml.append('    <axis xyz="0 0 1"/>')
        xml.append('    <limit lower="%s" upper="%s" velocity="%s" effort="%s"/>'
                   % (fmt(j["lo"]), fmt(j["hi"]), fmt(VELOCITY_LIMIT), fmt(EFFORT_LIMIT)))
    xml.append('  </joint>')
    return xml


def main():
    m = build()
    P = {k: v[:3, 3] for k, v in m.X_RL0.items()}
    vis = {}  # link -> (rgba, [parts])
    col = {}  # link -> list of ("box"|"cylinder"|"sphere", X_R_geom(4x4), size)
    torso_and_head(P, vis, col)
    arms(m, P, vis, col)

    os.makedirs(MESH_DIR, exist_ok=True)
    xml = ['<?xml version="1.0"?>',
           '<!-- iCub upper body for ppsbed. GENERATED by tools/gen_icub_urdf.py from the DH tables',
           '     of models/icub/README.md; do not edit by hand. Joint value q = DH angle - offset. -->',
           '<robot name="icub_upper_body">']
    materials = {}
    for link in m.links:
        xml += link_xml(link, m, vis, col, materials)
    for j in m.joints:
        xml += joint_xml(j)
    xml.append('</robot>')
    with open(os.path.join(OUT_DIR, "icub_upper_body.urdf"), "w") as f:
        f.write("\n".join(xml) + "\n")
    # Print the check values of the spec.
    for k in ("l_shoulder_2", "r_shoulder_2", "l_elbow_1", "l_forearm_skin", "l_palm", "r_palm", "l_eye_camera", "r_eye_camera"):
        print("%-16s %s" % (k, np.round(P[k], 4)))


if __name__ == "__main__":
    main()
