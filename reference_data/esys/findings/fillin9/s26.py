"""Y line: y from scaled substitution w = Y1*x: qa w^2 + (qb*Y1) w + qc*Y1^2 = 0, y = Y0 + w (several forms)"""
import pickle, collections, math
from yc import ycand
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
st=collections.Counter()
for (cl,yc), L in D.items():
    for c, res in L[:1500]:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        for disc in (2,):
            cc=ycand((v1,u1),(v2,u2),r1,r2,1.0,disc=disc)
            if cc is None: continue
            I=cc[2]; Y0,Y1=I['Y0'],I['Y1']; qa,qb,qc=I['qa'],I['qb'],I['qc']
            cands=[]
            for B,C in ((qb*Y1,qc*(Y1*Y1)),(qb*Y1,(qc*Y1)*Y1)):
                d=B*B-4*qa*C
                if d<0: continue
                s=math.sqrt(d)
                for w in ((-B-s)/(2*qa),(-B+s)/(2*qa)): cands+= [Y0+w]
            # r-like: y-quadratic in y directly: qa (y-Y0)^2 + qb Y1 (y-Y0) + qc Y1^2 expanded
            A2=qa; B2=qb*Y1-2*qa*Y0; C2=(qa*(Y0*Y0)-qb*Y1*Y0)+qc*(Y1*Y1)
            d=B2*B2-4*A2*C2
            if d>=0:
                s=math.sqrt(d); cands+=[(-B2-s)/(2*A2),(-B2+s)/(2*A2)]
            for sg in (1.0,-1.0):
                ol=res['Y',sg]
                if not ol[0]: continue
                k='%s '%(yc); st[k+'n']+=1
                st[k+'y in cands']+= ol[1][1] in cands
for k in sorted(st): print(k, st[k])
