#!/usr/bin/env python3
# Independent forward-kinematics reference for tests/arm_fk_test.cpp: parses the Webots TIAGo
# URDF itself (xml.etree), composes the joint origins (xyz, rpy as Rz*Ry*Rx) and axis rotations
# (Rodrigues, normalised axis) in plain Python floats, and prints link poses in base_link.
# Usage: urdf_fk_reference.py URDF TORSO Q1,...,Q7 [LINK ...]
import math
import sys
import xml.etree.ElementTree as ET


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def rpy(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr, 0],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr, 0],
            [-sp, cp * sr, cp * cr, 0], [0, 0, 0, 1]]


def origin(xyz, r):
    m = rpy(*r)
    for i in range(3):
        m[i][3] = xyz[i]
    return m


def axis_angle(a, q):
    n = math.sqrt(sum(v * v for v in a))
    x, y, z = (v / n for v in a)
    c, s, t = math.cos(q), math.sin(q), 1 - math.cos(q)
    return [[t * x * x + c, t * x * y - s * z, t * x * z + s * y, 0],
            [t * x * y + s * z, t * y * y + c, t * y * z - s * x, 0],
            [t * x * z - s * y, t * y * z + s * x, t * z * z + c, 0], [0, 0, 0, 1]]


def quat(m):  # Shepperd's method, then sign so that w >= 0
    tr = m[0][0] + m[1][1] + m[2][2]
    if tr > 0:
        s = math.sqrt(tr + 1) * 2
        q = [(m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s, s / 4]
    elif m[0][0] > m[1][1] and m[0][0] > m[2][2]:
        s = math.sqrt(1 + m[0][0] - m[1][1] - m[2][2]) * 2
        q = [s / 4, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s, (m[2][1] - m[1][2]) / s]
    elif m[1][1] > m[2][2]:
        s = math.sqrt(1 + m[1][1] - m[0][0] - m[2][2]) * 2
        q = [(m[0][1] + m[1][0]) / s, s / 4, (m[1][2] + m[2][1]) / s, (m[0][2] - m[2][0]) / s]
    else:
        s = math.sqrt(1 + m[2][2] - m[0][0] - m[1][1]) * 2
        q = [(m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, s / 4, (m[1][0] - m[0][1]) / s]
    return [-v for v in q] if q[3] < 0 else q


def main():
    root = ET.parse(sys.argv[1]).getroot()
    torso = float(sys.argv[2])
    qs = [float(v) for v in sys.argv[3].split(',')]
    values = {'torso_lift_joint': torso}
    values.update({'arm_%d_joint' % (i + 1): qs[i] for i in range(7)})
    joints = {}
    for j in root.iter('joint'):
        o = j.find('origin')
        xyz = [float(v) for v in o.get('xyz').split()] if o is not None else [0, 0, 0]
        r = [float(v) for v in o.get('rpy').split()] if o is not None else [0, 0, 0]
        a = j.find('axis')
        ax = [float(v) for v in a.get('xyz').split()] if a is not None else [1, 0, 0]
        joints[j.find('child').get('link')] = (j.find('parent').get('link'), j.get('name'),
                                                j.get('type'), xyz, r, ax)

    def pose(link):
        if link == 'base_link':
            return [[1.0 if i == k else 0.0 for k in range(4)] for i in range(4)]
        parent, name, kind, xyz, r, ax = joints[link]
        m = matmul(pose(parent), origin(xyz, r))
        q = values.get(name, 0.0)
        if kind == 'revolute':
            m = matmul(m, axis_angle(ax, q))
        elif kind == 'prismatic':
            n = math.sqrt(sum(v * v for v in ax))
            m = matmul(m, origin([q * v / n for v in ax], [0, 0, 0]))
        return m

    for link in sys.argv[4:] or ['arm_7_link', 'front']:
        name, _, off = link.partition('@')  # "front@z" = point (0, 0, z) of link front
        m = pose(name)
        if off:
            m = matmul(m, origin([0, 0, float(off)], [0, 0, 0]))
        print(link, ' '.join('%.17g' % m[i][3] for i in range(3)),
              ' '.join('%.17g' % v for v in quat(m)))


main()
