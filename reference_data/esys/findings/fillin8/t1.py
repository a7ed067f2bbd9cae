"""random 2^-8 grid cases, line = x axis (D=e_x) and y axis (D=e_y): score candidates (r, Mx, My bits)."""
import sys, random, collections; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
from cand import wp2
random.seed(1)
def g(a,b): return round(random.uniform(a,b)*256)/256
st = collections.Counter(); N=0
for it in range(400):
    u1,u2 = g(-2,2), g(-2,2); r1,r2 = g(0.3,1.5), g(0.3,1.5); v1 = g(0.1,2.5); v2 = g(0.1,2.5)
    for lab, p1, p2, D in (('X', [u1,v1], [u2,v2], [1.0,0.0]), ('Y', [v1,u1],[v2,u2],[0.0,1.0]),
                           ('Xn', [u1,-v1], [u2,-v2], [1.0,0.0]), ('Yn', [-v1,u1],[-v2,u2],[0.0,1.0])):
        o = fillinwp2(p1+[0.0], p2+[0.0], [0.0,0.0,0.0], D+[0.0], r1, r2)
        if not o[0]: continue
        st[lab+' ok'] += 1
        for param in (0,1):
          for q in (1,2):
            for rf in (0,1):
              c = wp2(p1,p2,[0.0,0.0],D,r1,r2,param,q,rf)
              if c is None: continue
              k = '%s p%d q%d rf%d' % (lab,param,q,rf)
              st[k+' r'] += c[1]==o[2]; st[k+' Mx'] += c[0][0]==o[1][0]; st[k+' My'] += c[0][1]==o[1][1]
for k in sorted(st): print(k, st[k])
