"""Y line: is lib y = Y0 + Y1*x_lib (the row at the library's own x)?  Other forms too."""
import sys, pickle, collections, math
sys.path.insert(0,'.')
from t4 import sets, setup
st = collections.Counter()
for name, cs in sets.items():
    for p1,p2,r1,r2,ol in cs:
        n, V0, V1 = setup(p1,p2,r1,r2)
        x = ol[1][0]; y = ol[1][1]
        e0 = 0.5*(((p2[0]*p2[0]+p2[1]*p2[1]) - (p1[0]*p1[0]+p1[1]*p1[1]) - r2*r2) + r1*r1)
        du = p2[1]-p1[1]; kk = (p2[0]-p1[0]) - (r1-r2)
        st[name+' V0+V1x'] += y == V0[1] + V1[1]*x
        st[name+' (e0-kk x)/du'] += y == (e0 - kk*x)/du
        st[name+' x==r'] += x == ol[2]
        st[name+' n'] += 1
for k in sorted(st): print(k, st[k])
