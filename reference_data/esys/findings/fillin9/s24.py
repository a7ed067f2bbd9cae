"""Y line: y = Y0 + Y1*x' for alternative (more accurate) roots x'"""
import pickle, collections, math
from yc import ycand
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
st=collections.Counter()
for (cl,yc), L in D.items():
    if yc=='pq': continue
    for c, res in L[:2000]:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        for disc in (1,2):
            cc=ycand((v1,u1),(v2,u2),r1,r2,1.0,disc=disc)
            if cc is None: continue
            I=cc[2]; Y0,Y1=I['Y0'],I['Y1']; qb,qc=I['qb'],I['qc']
            qa2=Y1*Y1; d2=qb*qb-4*qa2*qc
            xs={}
            if d2>=0:
                s2=math.sqrt(d2); xs['qaY1m']=(-qb-s2)/(2*qa2); xs['stab']=2*qc/(-qb+s2)
            qa=I['qa']; s=math.sqrt(I['d']); xs['wm']=2*qc/(-qb+s); xs['T']=cc[0]; xs['R']=R
            for sg in (1.0,-1.0):
                ol=res['Y',sg]
                if not ol[0]: continue
                k='%s d%d '%(yc,disc); st[k+'n']+=1
                for nm,xv in xs.items():
                    st[k+nm]+= (Y0+Y1*xv)==ol[1][1]
for k in sorted(st): print(k, st[k])
