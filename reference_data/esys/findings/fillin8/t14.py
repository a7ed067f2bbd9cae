"""D-odd disc ordering: swap the discs when (P2-P1).D > 0 (or < 0), then the global candidate."""
import sys, random, collections; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
from cand import wp2
random.seed(5)
def g(a,b): return round(random.uniform(a,b)*256)/256
st = collections.Counter()
for it in range(400):
    u1,u2 = g(-2,2), g(-2,2); r1,r2 = g(0.3,1.5), g(0.3,1.5); v1 = g(0.1,2.5); v2 = g(0.1,2.5)
    for lab,p1,p2 in (('X',[u1,v1],[u2,v2]),('Y',[v1,u1],[v2,u2])):
        for D in (([1.0,0.0],[-1.0,0.0]) if lab=='X' else ([0.0,1.0],[0.0,-1.0])):
            o = fillinwp2(p1+[0.0],p2+[0.0],[0.0,0.0,0.0],D+[0.0],r1,r2)
            if not o[0]: continue
            st[lab+' n'] += 1
            proj = (p2[0]-p1[0])*D[0] + (p2[1]-p1[1])*D[1]
            for rule in ('none','swap if >0','swap if <0'):
                sw = (rule=='swap if >0' and proj > 0) or (rule=='swap if <0' and proj < 0)
                a,b,ra,rb = (p2,p1,r2,r1) if sw else (p1,p2,r1,r2)
                for q in (1,2):
                    c = wp2(a,b,[0.0,0.0],D,ra,rb,0,q)
                    if c and c[1]==o[2]: st['%s %s q%d r' % (lab,rule,q)] += 1
                    if c and c[1]==o[2] and c[0][0]==o[1][0] and c[0][1]==o[1][1]: st['%s %s q%d all' % (lab,rule,q)] += 1
for k in sorted(st): print(k, st[k])
