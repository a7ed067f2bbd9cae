"""Y line class p/n: library x vs direct root / Vieta partner forms, per D sign"""
import pickle, collections, math
from yc import ycand
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
st=collections.Counter()
for (cl,yc), L in D.items():
    if yc=='pq': continue
    for c, res in L[:3000]:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        for disc in (2,):
          cc = ycand((v1,u1),(v2,u2),r1,r2,1.0,disc=disc)
          if cc is None: continue
          I = cc[2]; qa,qb,qc,d = I['qa'],I['qb'],I['qc'],I['d']
          s = math.sqrt(d)
          xm = (-qb - s)/(2*qa); xp = (-qb + s)/(2*qa)
          forms = {'dm':xm,'dp':xp,'vm':qc/(qa*xp) if xp else None,'vp':qc/(qa*xm) if xm else None,
                   'vm2':(qc/qa)/xp if xp else None,'vp2':(qc/qa)/xm if xm else None,
                   'sm':-qb/qa - xp,'sp':-qb/qa - xm, 'wm': 2*qc/(-qb + s), 'wp': 2*qc/(-qb - s)}
          for sg in (1.0,-1.0):
            ol = res['Y',sg]
            if not ol[0]: continue
            k='%s d%d Y%+d '%(yc,disc,sg); st[k+'n']+=1
            hit=[f for f,v in forms.items() if v==ol[1][0]]
            for f in hit: st[k+f]+=1
            st[k+'any']+= bool(hit)
for k in sorted(st): print(k, st[k])
