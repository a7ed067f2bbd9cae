import math
from fractions import Fraction as F
from exact8 import C, solve_exact
from common import n2
def exactp(*vals):
    return all(True for v in vals)
bad=[]
for ci,(ps,rs,o) in enumerate(C):
    p1=ps[0]
    a=[[pj[i]-p1[i] for i in range(3)]+[0.5*(n2(pj)-n2(p1))] for pj in ps[1:]]
    xs=solve_exact(ps)
    for k in range(3):
        u=(k+1)%3; w=(k+2)%3
        c2,c3,c4=a[0][u],a[1][u],a[2][u]
        idx=[w,k,3]
        E3=[a[1][i]*(c2*c4)-a[0][i]*(c3*c4) for i in idx]
        E4=[a[2][i]*(c2*c3)-a[0][i]*(c4*c3) for i in idx]
        # exactness check of stage1
        E3x=[F(a[1][i])*F(c2)*F(c4)-F(a[0][i])*F(c3)*F(c4) for i in idx]
        E4x=[F(a[2][i])*F(c2)*F(c3)-F(a[0][i])*F(c4)*F(c3) for i in idx]
        s1=all(F(x)==y for x,y in zip(E3+E4,E3x+E4x))
        D=E3[1]*E4[0]-E4[1]*E3[0]; N=E3[2]*E4[0]-E4[2]*E3[0]
        Dx=E3x[1]*E4x[0]-E4x[1]*E3x[0]; Nx=E3x[2]*E4x[0]-E4x[2]*E3x[0]
        nd=F(D)==Dx and F(N)==Nx
        v=N/D; lib=o[1][k]
        if v!=lib: bad.append((ci,k,s1,nd,float((F(lib)-xs[k])/F(math.ulp(float(xs[k])))),float((F(v)-xs[k])/F(math.ulp(float(xs[k])))) ))
for b in bad: print(b)
