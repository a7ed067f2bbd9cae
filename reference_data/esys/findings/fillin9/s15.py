"""Y line class p: is lib x = correctly rounded root of (qa_f, qb exact from Y1f, qc exact)? various qa choices"""
import pickle, collections, math
from fractions import Fraction as F
from yc import ycand
from decimal import Decimal, getcontext
getcontext().prec=80
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
def froot(qa,qb,qc):
    # smaller positive root exact-ish via Decimal
    qa=Decimal(qa.numerator)/Decimal(qa.denominator); qb=Decimal(qb.numerator)/Decimal(qb.denominator); qc=Decimal(qc.numerator)/Decimal(qc.denominator)
    d=qb*qb-4*qa*qc
    if d<0: return None
    s=d.sqrt(); xs=[(-qb-s)/(2*qa),(-qb+s)/(2*qa)]; xs=[x for x in xs if x>0]
    return float(min(xs)) if xs else None
st=collections.Counter(); n=0
for (cl,yc), L in D.items():
    if yc!='p': continue
    for c, res in L:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        cc = ycand((v1,u1),(v2,u2),r1,r2,1.0); I=cc[2]
        Y1=F(I['Y1']); Y0=F(I['Y0']); W=(F(-v2),Y0-F(u2)); S=F(r2)
        qbx=2*(W[0]+W[1]*Y1)-2*S
        qcx=(Y0*Y0+((F(v2)**2+F(u2)**2)-2*F(u2)*Y0))-S*S
        cands={'qaf': froot(F(I['qa']),qbx,qcx), 'qaY1': froot(Y1*Y1,qbx,qcx), 'T': cc[0],
               'qaf qbf': froot(F(I['qa']),F(I['qb']),qcx)}
        st['qc exact']+= F(I['qc'])==qcx
        for sg in (1.0,-1.0):
            ol=res['Y',sg]
            if not ol[0]: continue
            st['n']+=1
            for k,v in cands.items(): st[k]+= v==ol[1][0]
print(st)
