import pickle, math
from fractions import Fraction as F
from eqq import pre
cs=pickle.load(open('pyth.pkl','rb'))
def bits(q):
    q=F(q)
    if q==0: return 0
    n,d=abs(q.numerator),q.denominator
    if d&(d-1): return 999
    while n%2==0: n//=2
    return n.bit_length()
fails=[];oks=[]
for P,r,o in cs:
    q=pre(P,r)
    A=(F(q['A0']),F(q['A1']))
    p=[(F(a),F(b)) for a,b in P]
    rho2=(A[0]-p[0][0])**2+(A[1]-p[0][1])**2
    qex=rho2-F(r)**2
    R=F(o[2]); s=2*R+2*F(r); qinf=(s*s-4*F(r)**2)/4
    err=qinf-qex
    row={}
    for k in range(3):
        x,y=p[k]
        row['n%d'%k]=bits(x*x+y*y)
        row['A2'] = bits(A[0]**2+A[1]**2)
        row['pA%d'%k]=bits(x*A[0]+y*A[1])
        row['A2+n%d'%k]=bits(A[0]**2+A[1]**2+x*x+y*y)
        row['A2-2pA%d'%k]=bits(A[0]**2+A[1]**2-2*(x*A[0]+y*A[1]))
        row['n-2pA%d'%k]=bits(x*x+y*y-2*(x*A[0]+y*A[1]))
        row['L0_%d'%k]=bits(A[0]*(A[0]-2*x)); row['L1_%d'%k]=bits(A[1]*(A[1]-2*y))
        row['L0+L1_%d'%k]=bits(A[0]*(A[0]-2*x)+A[1]*(A[1]-2*y))
    (fails if err else oks).append((float(err),row))
keys=list(fails[0][1].keys())
for k in keys:
    mf=max(r[k] for e,r in fails); mo=max(r[k] for e,r in oks)
    print(k, 'fails: >53 in %d/%d'%(sum(r[k]>53 for e,r in fails),len(fails)), ' oks: >53 in %d/%d'%(sum(r[k]>53 for e,r in oks),len(oks)))
