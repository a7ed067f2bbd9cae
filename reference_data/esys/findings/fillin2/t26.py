import pickle, itertools
from t22 import C, n2
def det3(m,mode):
    if mode==0: return (m[0][0]*(m[1][1]*m[2][2]-m[1][2]*m[2][1])-m[0][1]*(m[1][0]*m[2][2]-m[1][2]*m[2][0])+m[0][2]*(m[1][0]*m[2][1]-m[1][1]*m[2][0]))
    if mode==1: # column 0 expansion
        return (m[0][0]*(m[1][1]*m[2][2]-m[1][2]*m[2][1])-m[1][0]*(m[0][1]*m[2][2]-m[0][2]*m[2][1])+m[2][0]*(m[0][1]*m[1][2]-m[0][2]*m[1][1]))
def solve(ps,mode,pm):
    p1=ps[0]
    a=[[pj[i]-p1[i] for i in range(3)] for pj in ps[1:]]
    b=[0.5*(n2(pj)-n2(p1)) for pj in ps[1:]]
    out=[]
    for k in range(3):
        e1=(k+1)%3
        P=(a[0][e1]*a[1][e1])*a[2][e1]
        mk=[row[:] for row in a]
        for j in range(3): mk[j][k]=b[j]
        Nk=det3(mk,mode); D=det3(a,mode)
        if pm==0: out.append((P*Nk)/(P*D))
        else: out.append(Nk/D)
    return out
for mode in (0,1):
  for pm in (0,1):
    m={}
    for bits,ps,r,o in C:
        x=solve(ps,mode,pm); mm=m.setdefault(bits,[0,0,0])
        for k in range(3): mm[k]+=x[k]==o[1][k]
    print(mode,pm,m)
