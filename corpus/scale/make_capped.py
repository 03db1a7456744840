#!/usr/bin/env python3
"""Writes capped-tetrahedron.off: the regular tetrahedron (1,1,1), (1,-1,-1), (-1,1,-1),
(-1,-1,1) scaled by 3000, with its face (1,1,1), (1,-1,-1), (-1,1,-1) replaced by a shallow
convex cap: NPTS random interior points of the face (seed 42, integer barycentric weights
over 30) lifted outward along (1, 1, -1) on a paraboloid that is zero at the corners (LIFT
scales its height); hull faces by brute force over vertex triples, exact integers.
Above the candidate filter's threshold (100,000 quadruples) with few P3 quadruples: only a
cap triangle near the face's centre with the three other faces passes.

    python3 make_capped.py 20 10 capped-tetrahedron.off   # 44 faces, 31 P3 quadruples at mu = 1/4
"""
import itertools, random
from fractions import Fraction
import sys
S = 3000
NPTS = int(sys.argv[1]); LIFT = int(sys.argv[2])
A, B, C, D = [(x*S, y*S, z*S) for (x, y, z) in [(1,1,1),(1,-1,-1),(-1,1,-1),(-1,-1,1)]]
def sub(a,b): return tuple(x-y for x,y in zip(a,b))
def add(a,b): return tuple(x+y for x,y in zip(a,b))
def cross(a,b): return (a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0])
def dot(a,b): return sum(x*y for x,y in zip(a,b))
random.seed(42)
W = 30
pts = []
used = set()
while len(pts) < NPTS:
    w1 = random.randint(4, W-8); w2 = random.randint(4, W-4-w1); w3 = W - w1 - w2
    if w3 < 4 or (w1,w2) in used: continue
    used.add((w1,w2))
    p = tuple((w1*a + w2*b + w3*c)//W for a,b,c in zip(A,B,C))
    # paraboloid: zero at the corners, positive inside; lift along (1,1,-1)
    cen = tuple(Fraction(a+b+c,3) for a,b,c in zip(A,B,C))
    R2 = dot(sub(A,cen), sub(A,cen)); q = sub(p,cen)
    t = int((R2 - dot(q,q)) * Fraction(LIFT, 40*S*3))
    pts.append(add(p, (t, t, -t)))
allp = [A,B,C,D] + pts
n = len(allp)
faces = []
for i,j,k in itertools.combinations(range(n),3):
    nrm = cross(sub(allp[j],allp[i]), sub(allp[k],allp[i]))
    if nrm == (0,0,0): continue
    s = [dot(nrm, sub(allp[l], allp[i])) for l in range(n) if l not in (i,j,k)]
    if all(x <= 0 for x in s): faces.append((i,j,k,nrm))
    elif all(x >= 0 for x in s): faces.append((i,k,j,tuple(-c for c in nrm)))
# group coplanar
planes = {}
for i,j,k,nrm in faces:
    from math import gcd
    g = gcd(gcd(abs(nrm[0]),abs(nrm[1])),abs(nrm[2]))
    key = (tuple(c//g for c in nrm), dot(tuple(c//g for c in nrm), allp[i]))
    planes.setdefault(key, set()).update((i,j,k))
out = []
for (nrm,_), vs in planes.items():
    vs = list(vs)
    # order around centroid in the plane
    import math
    c = [sum(allp[v][d] for v in vs)/len(vs) for d in range(3)]
    u = sub(allp[vs[0]], c); u = tuple(float(x) for x in u)
    w = cross(nrm, u)
    vs.sort(key=lambda v: math.atan2(dot(sub(allp[v],c), w), dot(sub(allp[v],c), u)))
    out.append(vs)
print(len(out), "faces", n, "vertices")
with open(sys.argv[3],"w") as f:
    f.write("OFF\n# regular tetrahedron (edge 6000 sqrt 2), one face replaced by a shallow convex cap of %d triangles (make_capped.py %d %d, seed 42)\n%d %d 0\n"%(len(out)-3,NPTS,LIFT,n,len(out)))
    for p in allp: f.write("%d %d %d\n"%p)
    for vs in out: f.write("%d %s\n"%(len(vs)," ".join(map(str,vs))))
