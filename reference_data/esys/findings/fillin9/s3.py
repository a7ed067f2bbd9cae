"""Y line (x = v, y = u) exact-answer cases by class (e0/du 'p', kk/du 'q'); exactness for D = +e_y and -e_y.
X line too (classes of fillin7). writes /tmp/f9/yex.pkl"""
import sys, pickle, collections; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
from fractions import Fraction as F
def isdy(q): d = q.denominator; return d & (d-1) == 0
allc = pickle.load(open('/tmp/f7/ex2.pkl','rb'))
out = collections.defaultdict(list); st = collections.Counter()
for cl, cs in allc.items():
    for c in cs:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        du = F(u2)-F(u1); kk = (F(v2)+F(r2))-(F(v1)+F(r1))
        e0 = ((F(u2)**2+F(v2)**2) - (F(u1)**2+F(v1)**2) - F(r2)**2 + F(r1)**2)/2
        if du == 0: continue
        yc = ('p' if isdy(e0/du) else '') + ('q' if isdy(kk/du) else '') or 'n'
        res = {}
        for sg in (1.0,-1.0):
            ol = fillinwp2([v1,u1,0.0],[v2,u2,0.0],[0.0,0.0,0.0],[0.0,sg,0.0],r1,r2)
            res['Y',sg] = ol
            key = 'Y'+str(int(sg))+' '+yc
            st[key+' cases'] += 1
            if ol[0]: st[key+' x exact'] += ol[1][0]==R; st[key+' y exact'] += ol[1][1]==X
            ol = fillinwp2([u1,v1,0.0],[u2,v2,0.0],[0.0,0.0,0.0],[sg,0.0,0.0],r1,r2)
            res['X',sg] = ol
            key = 'X'+str(int(sg))+' '+cl
            st[key+' cases'] += 1
            if ol[0]: st[key+' r exact'] += ol[2]==R; st[key+' x exact'] += ol[1][0]==X
        out[(cl,yc)].append((c, res))
pickle.dump(dict(out), open('/tmp/f9/yex.pkl','wb'))
for k in sorted(st): print(k, st[k])
