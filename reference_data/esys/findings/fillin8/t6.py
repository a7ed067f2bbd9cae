"""Y line: lib y from a circle given lib x (=r)?  y = P.y -/+ sqrt(...) forms."""
import sys, pickle, collections, math
from t4 import sets
st = collections.Counter()
for name, cs in sets.items():
    for p1,p2,r1,r2,ol in cs:
        x = ol[1][0]; y = ol[1][1]
        st[name+' n'] += 1
        for qd,(P,rq) in ((1,(p1,r1)),(2,(p2,r2))):
            forms = {}
            t = x + rq; w = x - P[0]
            forms['tt-ww'] = t*t - w*w
            forms['(t-w)(t+w)'] = (t - w)*(t + w)
            forms['rq(2x+rq)-(..)'] = (rq*(2*x + rq)) - ((P[0]*P[0]) - 2*x*P[0])
            forms['(rq+P)(2x+rq-P)'] = (rq + P[0])*((2*x + rq) - P[0])
            for fk, W in forms.items():
                if W < 0: continue
                s = math.sqrt(W)
                for sg in (-1, 1):
                    st['%s q%d %s %+d' % (name, qd, fk, sg)] += (P[1] + sg*s) == y
for k in sorted(st): print(k, st[k])
