# 8-bit cases: library vs exact solution (Fractions) vs fillin2 scheme
import pickle, os, math
from fractions import Fraction as F
from common import *
PK='/tmp/f5/b8.pkl'
if os.path.exists(PK): C=pickle.load(open(PK,'rb'))
else:
    C=gen(300,8,bits=8); pickle.dump(C,open(PK,'wb'))
def solve_exact(ps):
    p1=ps[0]
    A=[[F(pj[i])-F(p1[i]) for i in range(3)] for pj in ps[1:]]
    b=[F(1,2)*(sum(F(x)**2 for x in pj)-sum(F(x)**2 for x in p1)) for pj in ps[1:]]
    def det(M): return (M[0][0]*(M[1][1]*M[2][2]-M[1][2]*M[2][1])-M[0][1]*(M[1][0]*M[2][2]-M[1][2]*M[2][0])+M[0][2]*(M[1][0]*M[2][1]-M[1][1]*M[2][0]))
    d=det(A); out=[]
    for k in range(3):
        Mk=[row[:] for row in A]
        for j in range(3): Mk[j][k]=b[j]
        out.append(det(Mk)/d)
    return out
def ulpd(a,b): return (a-b)/math.ulp(b) if b!=0 else float('inf')
from collections import Counter
cnt=Counter(); tot=0; cr=0
for ps,rs,o in C:
    xs=solve_exact(ps)
    for k in range(3):
        v=float(xs[k]); lib=o[1][k]
        cr+= v==lib
        e=float((F(lib)-xs[k])/F(math.ulp(v)))
        cnt[round(e*4)/4]+=1
print('lib == correctly rounded exact:',cr,'of',3*len(C))
print(sorted(cnt.items()))
