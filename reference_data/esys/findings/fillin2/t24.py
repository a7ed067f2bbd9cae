import pickle
from fractions import Fraction as Fr
C=pickle.load(open('bits.pkl','rb'))
def n2(p): return p[0]*p[0]+p[1]*p[1]+p[2]*p[2]
from t22 import rows, S
stat={}
for bits,ps,r,o in C:
    P=[[Fr(x) for x in p] for p in ps]
    a=[[P[j][i]-P[0][i] for i in range(3)] for j in (1,2,3)]
    b=[(n2(P[j])-n2(P[0]))/2 for j in (1,2,3)]
    import itertools
    def det3(m): return (m[0][0]*(m[1][1]*m[2][2]-m[1][2]*m[2][1])-m[0][1]*(m[1][0]*m[2][2]-m[1][2]*m[2][0])+m[0][2]*(m[1][0]*m[2][1]-m[1][1]*m[2][0]))
    D=det3(a)
    for k in range(3):
        mk=[row[:] for row in a]
        for j in range(3): mk[j][k]=b[j]
        ex=float(det3(mk)/D)
        E3,E4=rows(ps,k); mine=S['cross'](E3,E4)
        key=(bits, o[1][k]==ex, mine==o[1][k], mine==ex)
        stat[key]=stat.get(key,0)+1
for k,v in sorted(stat.items()): print('bits %d lib==exact %s mine==lib %s mine==exact %s'%k, v)
