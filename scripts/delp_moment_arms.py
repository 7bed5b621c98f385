#!/usr/bin/env python3
"""Moment arms of stance's muscle groups from an OpenSim gait2392 model file (the lower-limb
geometry of Delp et al. 1990, IEEE TBME 37:757; the back joint and erector spinae of Anderson &
Pandy 1999), for sim/mujoco/moment_arms.cpp.

Usage: scripts/delp_moment_arms.py PATH/TO/gait2392_thelen2003muscle.osim

The model is not part of stance: give the path of a copy (e.g. opensim-org/opensim-models,
Models/Gait2392_Simbody/gait2392_thelen2003muscle.osim). The script reads the right side's
joints (CustomJoint spatial transforms: rotations about their axes, translations along theirs in
the parent frame, each a linear, constant or SimmSpline function of one coordinate) and the
muscles' path points (fixed, conditional, moving), computes each muscle-tendon length L as the
sum of the straight segments between the active points (gait2392 has no wrap objects), and the
moment arm r = -dL/dq by central differences (h = 1e-6 rad) at the knots printed. Every other
coordinate stays at 0 (the model's upright reference posture).

A group's moment arm is the max-isometric-force-weighted mean of its members' arms (members that
cross the DOF): the group moment is sum(F_i r_i), and each member's force scales with its F0.

Output: per group and DOF, the knots (in stance's DOF sense, sim/muscle_table.hpp: ankle
plantarflexion, knee extension, hip extension, hip abduction, trunk extension) and the arms in
metres, signed in that sense, as C++ initializer lists.
"""
import math
import sys
import xml.etree.ElementTree as ET

H = 1e-6
SWITCH_STEP = math.radians(0.01)


def floats(text):
    return [float(v) for v in text.split()]


# --- SimmSpline: a cubic spline through the knots whose end conditions match the third
# derivative of the cubic through the first (last) four knots (the spline of Forsythe, Malcolm
# & Moler 1977, Computer Methods for Mathematical Computations §4.4, which SIMM and OpenSim's
# SimmSpline use); two knots: the straight line.
class Spline:
    def __init__(self, x, y):
        self.x, self.y = x, y
        n = len(x)
        self.b, self.c, self.d = [0.0] * n, [0.0] * n, [0.0] * n
        if n < 2:
            raise ValueError("spline with fewer than two knots")
        if n == 2:
            self.b[0] = self.b[1] = (y[1] - y[0]) / (x[1] - x[0])
            return
        nm1 = n - 1
        b, c, d = self.b, self.c, self.d
        d[0] = x[1] - x[0]
        c[1] = (y[1] - y[0]) / d[0]
        for i in range(1, nm1):
            d[i] = x[i + 1] - x[i]
            b[i] = 2.0 * (d[i - 1] + d[i])
            c[i + 1] = (y[i + 1] - y[i]) / d[i]
            c[i] = c[i + 1] - c[i]
        b[0] = -d[0]
        b[nm1] = -d[n - 2]
        c[0] = c[nm1] = 0.0
        if n > 3:
            c[0] = c[2] / (x[3] - x[1]) - c[1] / (x[2] - x[0])
            c[nm1] = c[n - 2] / (x[nm1] - x[n - 3]) - c[n - 3] / (x[n - 2] - x[n - 4])
            c[0] = c[0] * d[0] * d[0] / (x[3] - x[0])
            c[nm1] = -c[nm1] * d[n - 2] * d[n - 2] / (x[nm1] - x[n - 4])
        for i in range(1, n):
            t = d[i - 1] / b[i - 1]
            b[i] -= t * d[i - 1]
            c[i] -= t * c[i - 1]
        c[nm1] /= b[nm1]
        for i in range(n - 2, -1, -1):
            c[i] = (c[i] - d[i] * c[i + 1]) / b[i]
        b[nm1] = (y[nm1] - y[n - 2]) / d[n - 2] + d[n - 2] * (c[n - 2] + 2.0 * c[nm1])
        for i in range(nm1):
            b[i] = (y[i + 1] - y[i]) / d[i] - d[i] * (c[i + 1] + 2.0 * c[i])
            d[i] = (c[i + 1] - c[i]) / d[i]
            c[i] = 3.0 * c[i]
        c[nm1] = 3.0 * c[nm1]
        d[nm1] = d[n - 2]

    def __call__(self, u):
        x, y = self.x, self.y
        n = len(x)
        if n == 2:
            return y[0] + self.b[0] * (u - x[0])
        # Outside the knots: the end's tangent line.
        if u < x[0]:
            return y[0] + self.b[0] * (u - x[0])
        if u > x[-1]:
            return y[-1] + self.b[-1] * (u - x[-1])
        i = 0
        while i < n - 2 and u >= x[i + 1]:
            i += 1
        dx = u - x[i]
        return y[i] + dx * (self.b[i] + dx * (self.c[i] + dx * self.d[i]))


def function_of(elem):
    """The transform function inside a TransformAxis or a MovingPathPoint location element."""
    for child in elem:
        tag = child.tag
        if tag == "LinearFunction":
            a, b = floats(child.find("coefficients").text)
            return lambda q, a=a, b=b: a * q + b
        if tag == "Constant":
            v = float(child.find("value").text)
            return lambda q, v=v: v
        if tag == "SimmSpline":
            return Spline(floats(child.find("x").text), floats(child.find("y").text))
    raise ValueError("no supported function in <%s>" % elem.tag)


# --- small 3-D algebra (rotation matrices as row lists)
def rot(axis, angle):
    n = math.sqrt(sum(a * a for a in axis))
    x, y, z = (a / n for a in axis)
    c, s = math.cos(angle), math.sin(angle)
    t = 1.0 - c
    return [[t * x * x + c, t * x * y - s * z, t * x * z + s * y],
            [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
            [t * x * z - s * y, t * y * z + s * x, t * z * z + c]]


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def apply(r, v):
    return [sum(r[i][k] * v[k] for k in range(3)) for i in range(3)]


def add(a, b):
    return [a[i] + b[i] for i in range(3)]


IDENTITY = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]


class Joint:
    def __init__(self, elem):
        frames = {}
        for f in elem.find("frames"):
            parent = f.find("socket_parent").text.split("/")[-1]
            if any(abs(v) > 0 for v in floats(f.find("orientation").text)):
                raise ValueError("joint %s: rotated offset frames are not supported" % elem.get("name"))
            frames[f.get("name")] = (parent, floats(f.find("translation").text))
        self.parent, self.parent_offset = frames[elem.find("socket_parent_frame").text]
        self.child, self.child_offset = frames[elem.find("socket_child_frame").text]
        self.axes = []
        for ta in elem.find("SpatialTransform"):
            coords = (ta.find("coordinates").text or "").split()
            self.axes.append((ta.get("name"), coords[0] if coords else None,
                              floats(ta.find("axis").text), function_of(ta)))

    def transform(self, q):
        """Child frame in the parent body frame: (R, p)."""
        r = IDENTITY
        t = [0.0, 0.0, 0.0]
        for name, coord, axis, fn in self.axes:
            v = fn(q.get(coord, 0.0)) if coord else fn(0.0)
            if name.startswith("rotation"):
                r = matmul(r, rot(axis, v))
            else:
                t = add(t, [a * v for a in axis])
        p = add(self.parent_offset, t)
        p = add(p, apply(r, [-c for c in self.child_offset]))
        return r, p


class Model:
    def __init__(self, path):
        root = ET.parse(path).getroot().find("Model")
        self.joints = {}
        for j in root.find("JointSet").find("objects"):
            joint = Joint(j)
            self.joints[joint.child] = joint
        self.muscles = {}
        for force in root.find("ForceSet").find("objects"):
            gp = force.find("GeometryPath")
            if gp is None:
                continue
            points = []
            for p in gp.find("PathPointSet").find("objects"):
                body = p.find("socket_parent_frame").text.split("/")[-1]
                if p.tag == "PathPoint":
                    loc = floats(p.find("location").text)
                    points.append((body, lambda q, loc=loc: loc, None))
                elif p.tag == "ConditionalPathPoint":
                    loc = floats(p.find("location").text)
                    coord = p.find("socket_coordinate").text.split("/")[-1]
                    lo, hi = floats(p.find("range").text)
                    points.append((body, lambda q, loc=loc: loc, (coord, lo, hi)))
                elif p.tag == "MovingPathPoint":
                    fs = []
                    for axis in "xyz":
                        coord = p.find("socket_%s_coordinate" % axis).text.split("/")[-1]
                        fs.append((coord, function_of(p.find("%s_location" % axis))))
                    points.append((body, lambda q, fs=fs: [f(q.get(c, 0.0)) for c, f in fs], None))
                else:
                    raise ValueError("muscle %s: path point type %s" % (force.get("name"), p.tag))
            if gp.find("PathWrapSet").find("objects"):
                raise ValueError("muscle %s wraps: not supported" % force.get("name"))
            f0 = float(force.find("max_isometric_force").text)
            self.muscles[force.get("name")] = (points, f0)

    def body_pose(self, body, q, cache):
        if body in cache:
            return cache[body]
        if body not in self.joints:  # ground
            pose = (IDENTITY, [0.0, 0.0, 0.0])
        else:
            joint = self.joints[body]
            rp, pp = self.body_pose(joint.parent, q, cache)
            r, p = joint.transform(q)
            pose = (matmul(rp, r), add(pp, apply(rp, p)))
        cache[body] = pose
        return pose

    def length(self, muscle, q):
        points, _ = self.muscles[muscle]
        cache = {}
        world = []
        for body, loc, cond in points:
            if cond is not None:
                coord, lo, hi = cond
                if not lo <= q.get(coord, 0.0) <= hi:
                    continue
            r, p = self.body_pose(body, q, cache)
            world.append(add(p, apply(r, loc(q))))
        return sum(math.dist(world[i], world[i + 1]) for i in range(len(world) - 1))

    def moment_arm_at(self, muscle, coord, value):
        q_plus, q_minus = {coord: value + H}, {coord: value - H}
        return -(self.length(muscle, q_plus) - self.length(muscle, q_minus)) / (2.0 * H)

    def moment_arm(self, muscle, coord, value):
        """At `value`; where a conditional path point switches there (the length jumps, the
        difference is metres), the mean of the arms 0.01 deg either side."""
        r = self.moment_arm_at(muscle, coord, value)
        if abs(r) < 0.5:
            return r
        sides = [self.moment_arm_at(muscle, coord, value + d) for d in (-SWITCH_STEP, SWITCH_STEP)]
        sides = [v for v in sides if abs(v) < 0.5]
        return sum(sides) / len(sides)


# stance's DOF (sim/muscle_table.hpp MuscleDof) -> the model's coordinate and the sign s with
# stance angle = s * model coordinate; knots in stance's sense, degrees.
DOFS = {
    "ankle_pf": ("ankle_angle_r", -1.0, list(range(-30, 41, 10))),
    # Every 5 deg, up to 5 deg of hyperextension (rung 2's knee stop): some of the model's
    # conditional path points switch at 10 deg of hyperextension, its range's end.
    "knee_ext": ("knee_angle_r", +1.0, list(range(-90, 6, 5))),
    "hip_ext": ("hip_flexion_r", -1.0, list(range(-90, 21, 10))),
    "hip_abd": ("hip_adduction_r", -1.0, list(range(-30, 31, 10))),
    "trunk_ext": ("lumbar_extension", +1.0, list(range(-30, 31, 10))),
}

# stance's groups (sim/muscle_table.cpp) -> gait2392's right-side muscles, and the DOFs stance's
# table gives each group.
GROUPS = {
    "gs": (["soleus_r", "med_gas_r", "lat_gas_r"], ["ankle_pf", "knee_ext"]),
    "ta": (["tib_ant_r"], ["ankle_pf"]),
    "va": (["vas_med_r", "vas_int_r", "vas_lat_r"], ["knee_ext"]),
    "vl": (["vas_lat_r"], ["knee_ext"]),
    "am": (["add_mag1_r", "add_mag2_r", "add_mag3_r"], ["hip_ext", "hip_abd"]),
    "gx": (["glut_max1_r", "glut_max2_r", "glut_max3_r"], ["hip_ext"]),
    "sm": (["semimem_r"], ["hip_ext", "hip_abd", "knee_ext"]),
    "le": (["ercspn_r"], ["trunk_ext"]),
    "te": (["ercspn_r"], ["trunk_ext"]),
    "rf": (["rect_fem_r"], ["hip_ext", "knee_ext"]),
    "gm": (["glut_med1_r", "glut_med2_r", "glut_med3_r"], ["hip_abd"]),
    "ab": (["add_brev_r"], ["hip_abd"]),
    "ip": (["iliacus_r", "psoas_r"], ["hip_ext"]),
    "tf": (["tfl_r"], ["hip_ext", "hip_abd", "knee_ext"]),
    "sa": (["sar_r"], ["hip_ext", "knee_ext"]),
}


def group_arm(model, members, dof, angle_deg):
    coord, s, _ = DOFS[dof]
    q = s * math.radians(angle_deg)
    total_f, total = 0.0, 0.0
    for m in members:
        r = s * model.moment_arm(m, coord, q)
        if abs(model.moment_arm(m, coord, 0.0)) < 1e-6:
            continue  # does not cross this DOF (soleus at the knee)
        f0 = model.muscles[m][1]
        total_f += f0
        total += f0 * r
    return total / total_f


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    model = Model(sys.argv[1])
    for group, (members, dofs) in GROUPS.items():
        for dof in dofs:
            knots = DOFS[dof][2]
            arms = [group_arm(model, members, dof, a) for a in knots]
            print("// %s %s (%s)" % (group, dof, ", ".join(members)))
            print("{\"%s\", D::%s, %d, %d, %d, {%s}}," % (
                group, dof, knots[0], knots[1] - knots[0], len(knots),
                ", ".join("%.4f" % r for r in arms)))


if __name__ == "__main__":
    main()
