# stage-2 alternatives with stage-1 rows R_j = row_j*(c_a*c_b): expanded cross products, cofactor sums
import pickle, itertools
from common import *
C8=pickle.load(open('/tmp/f5/b8.pkl','rb')); CG=pickle.load(open('/tmp/f5/eq.pkl','rb'))
def rows(ps):
    p1=ps[0]
    return [[pj[i]-p1[i] for i in range(3)]+[0.5*(n2(pj)-n2(p1))] for pj in ps[1:]]
def cand(ps,k,v):
    a2,a3,a4=rows(ps); u=(k+1)%3; w=(k+2)%3
    c2,c3,c4=a2[u],a3[u],a4[u]
    R2=[x*(c3*c4) for x in a2]; R3=[x*(c2*c4) for x in a3]; R4=[x*(c2*c3) for x in a4]
    def X(A,B,i,j): return A[i]*B[j]-B[i]*A[j]
    if v=='exp1':   # D = (R3k R4w - R4k R3w) - (R3k R2w - R2k R3w) - (R2k R4w - R4k R2w)
        D=X(R3,R4,k,w)-X(R3,R2,k,w)-X(R2,R4,k,w); N=X(R3,R4,3,w)-X(R3,R2,3,w)-X(R2,R4,3,w)
    elif v=='exp2':
        D=X(R3,R4,k,w)+X(R2,R3,k,w)+X(R4,R2,k,w); N=X(R3,R4,3,w)+X(R2,R3,3,w)+X(R4,R2,3,w)
    elif v=='exp3':
        D=X(R2,R3,k,w)+X(R3,R4,k,w)+X(R4,R2,k,w); N=X(R2,R3,3,w)+X(R3,R4,3,w)+X(R4,R2,3,w)
    elif v=='exp4':
        D=X(R4,R2,k,w)+X(R2,R3,k,w)+X(R3,R4,k,w); N=X(R4,R2,3,w)+X(R2,R3,3,w)+X(R3,R4,3,w)
    elif v=='cof':  # N = b2*C2+b3*C3+b4*C4 with E-based cofactors
        E3=[R3[i]-R2[i] for i in range(4)]; E4=[R4[i]-R2[i] for i in range(4)]
        D=E3[k]*E4[w]-E4[k]*E3[w]
        # N = E3b*E4w - E4b*E3w expanded in b's: (R3b-R2b)E4w-(R4b-R2b)E3w
        N=(R3[3]*E4[w]-R4[3]*E3[w])-R2[3]*(E4[w]-E3[w])
    elif v=='cof2':
        E3=[R3[i]-R2[i] for i in range(4)]; E4=[R4[i]-R2[i] for i in range(4)]
        D=E3[k]*E4[w]-E4[k]*E3[w]
        N=R3[3]*E4[w]-R2[3]*E4[w]-R4[3]*E3[w]+R2[3]*E3[w]
    elif v=='cof3':
        E3=[R3[i]-R2[i] for i in range(4)]; E4=[R4[i]-R2[i] for i in range(4)]
        D=E3[k]*E4[w]-E4[k]*E3[w]
        N=a3[3]*((c2*c4)*E4[w])-a4[3]*((c2*c3)*E3[w])-a2[3]*((c3*c4)*(E4[w]-E3[w]))
    return N/D
for v in ('exp1','exp2','exp3','exp4','cof','cof2','cof3'):
    out=[]
    for C in (C8,CG):
        m=[0,0,0]
        for ps,rs,o in C:
            for k in range(3):
                try: m[k]+=cand(ps,k,v)==o[1][k]
                except ZeroDivisionError: pass
        out.append(m)
    print(v,out)
