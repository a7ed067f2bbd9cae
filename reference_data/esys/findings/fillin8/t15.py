"""trig normal: n = (-sin t, cos t) or (sin t, -cos t), t = atan2(D.y, D.x), then the global candidate.
Y and X lines, both D signs."""
import sys, random, collections, math; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
import cand
random.seed(5)
def g(a,b): return round(random.uniform(a,b)*256)/256
st = collections.Counter()
def wp2trig(p1,p2,D,r1,r2,q,form):
    t = math.atan2(D[1], D[0])
    if form == 0: n = [-math.sin(t), math.cos(t)]
    else: n = [math.cos(t + math.pi/2), math.sin(t + math.pi/2)]
    # feed n as a 'direction' whose normal is n: cand uses n = (-D.y/L, D.x/L); so D' = (n.y, -n.x)
    return cand.wp2(p1,p2,[0.0,0.0],[n[1], -n[0]],r1,r2,0,q)
for it in range(400):
    u1,u2 = g(-2,2), g(-2,2); r1,r2 = g(0.3,1.5), g(0.3,1.5); v1 = g(0.1,2.5); v2 = g(0.1,2.5)
    for lab,p1,p2,Ds in (('X',[u1,v1],[u2,v2],([1.0,0.0],[-1.0,0.0])),('Y',[v1,u1],[v2,u2],([0.0,1.0],[0.0,-1.0]))):
        for D in Ds:
            o = fillinwp2(p1+[0.0],p2+[0.0],[0.0,0.0,0.0],D+[0.0],r1,r2)
            if not o[0]: continue
            k = '%s D%+d' % (lab, D[0]+D[1]); st[k+' n'] += 1
            for form in (0,1):
                for q in (1,2):
                    c = wp2trig(p1,p2,D,r1,r2,q,form)
                    if c and c[1]==o[2]: st['%s f%d q%d r' % (k,form,q)] += 1
for k in sorted(st): print(k, st[k])
