# family search for the 3D linear part (equal radii): stage-1 product orders per row, stage-2 variants
import itertools, pickle, os
from common import *
PK='/tmp/f5/eq.pkl'
if os.path.exists(PK): C=pickle.load(open(PK,'rb'))
else:
    C=gen(300,11); pickle.dump(C,open(PK,'wb'))
def scale(q,ca,cb,o):
    if o==0: return q*(ca*cb)
    if o==1: return (q*ca)*cb
    if o==2: return (q*cb)*ca
def E(rowj,row2,cj,c2,co,o):
    # returns rowj*c2*co - row2*cj*co, entries list
    if o<3: return [scale(x,c2,co,o)-scale(y,cj,co,o) for x,y in zip(rowj,row2)]
    if o==3: return [(x*c2-y*cj)*co for x,y in zip(rowj,row2)]
    if o==4: return [co*(x*c2-y*cj) for x,y in zip(rowj,row2)]
    # mixed: rowj scaled one way, row2 another
    if o==5: return [x*(c2*co)-(y*cj)*co for x,y in zip(rowj,row2)]
    if o==6: return [x*(c2*co)-(y*co)*cj for x,y in zip(rowj,row2)]
    if o==7: return [(x*c2)*co-y*(cj*co) for x,y in zip(rowj,row2)]
    if o==8: return [(x*co)*c2-y*(cj*co) for x,y in zip(rowj,row2)]
NO=9
S={
 'cross':lambda E3,E4:(E3[2]*E4[0]-E4[2]*E3[0])/(E3[1]*E4[0]-E4[1]*E3[0]),
 'crossT':lambda E3,E4:(E4[0]*E3[2]-E3[0]*E4[2])/(E4[0]*E3[1]-E3[0]*E4[1]),
 'g1':lambda E3,E4:(E3[2]-E3[0]/E4[0]*E4[2])/(E3[1]-E3[0]/E4[0]*E4[1]),
 'g2':lambda E3,E4:(E4[2]-E4[0]/E3[0]*E3[2])/(E4[1]-E4[0]/E3[0]*E3[1]),
 'g3':lambda E3,E4:(E3[2]-E3[0]*(E4[2]/E4[0]))/(E3[1]-E3[0]*(E4[1]/E4[0])),
 'g4':lambda E3,E4:(E4[2]-E4[0]*(E3[2]/E3[0]))/(E4[1]-E4[0]*(E3[1]/E3[0])),
 'n1':lambda E3,E4:(E3[2]/E3[0]-E4[2]/E4[0])/(E3[1]/E3[0]-E4[1]/E4[0]),
}
def rows(ps):
    p1=ps[0]
    return [[pj[i]-p1[i] for i in range(3)]+[0.5*(n2(pj)-n2(p1))] for pj in ps[1:]]
res=[]
pre=[rows(ps) for ps,rs,o in C]
for o3,o4 in itertools.product(range(NO),range(NO)):
    for nm,f in S.items():
        m=[0,0,0,0]
        for (ps,rs,o),R in zip(C,pre):
            a2,a3,a4=R; ok=True
            for k in range(3):
                u=(k+1)%3; w=(k+2)%3
                c2,c3,c4=a2[u],a3[u],a4[u]
                sel=lambda row:[row[w],row[k],row[3]]
                E3=E(sel(a3),sel(a2),c3,c2,c4,o3)
                E4=E(sel(a4),sel(a2),c4,c2,c3,o4)
                try: v=f(E3,E4)
                except ZeroDivisionError: v=None
                e=v==o[1][k]; m[k]+=e; ok&=e
            m[3]+=ok
        res.append((sum(m[:3]),o3,o4,nm,m))
res.sort(reverse=True)
for x in res[:15]: print(x)
