import sys, random, math, pickle
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillin3
from c3diag import n2
random.seed(22)
def q(x,b): return round(x*2**b)/2**b
C=[]
for bits in (8,9,10):
    cnt=0
    while cnt<200:
        ps=[[q(random.uniform(-1,1),bits) for _ in range(3)] for _ in range(4)]
        r=random.uniform(0.05,0.3)
        o=fillin3(*ps,r,r,r,r)
        if not o[0]: continue
        cnt+=1; C.append((bits,ps,r,o))
pickle.dump(C,open('bits.pkl','wb'))
def rows(ps,k):
    p1=ps[0]
    E=[([pj[i]-p1[i] for i in range(3)],0.5*(n2(pj)-n2(p1))) for pj in ps[1:]]
    e1=(k+1)%3; e2=(k+2)%3
    (Ap,bp),(Aj,bj),(Al,bl)=E
    cp,cj,cl=Ap[e1],Aj[e1],Al[e1]
    def row(Aq,bq,cq,co):
        return [Aq[i]*(cp*co)-Ap[i]*(cq*co) for i in (e2,k)]+[bq*(cp*co)-bp*(cq*co)]
    return row(Aj,bj,cj,cl), row(Al,bl,cl,cj)
S={
 'cross':lambda E3,E4:(E3[2]*E4[0]-E4[2]*E3[0])/(E3[1]*E4[0]-E4[1]*E3[0]),
 'g1':lambda E3,E4:(E3[2]-E3[0]/E4[0]*E4[2])/(E3[1]-E3[0]/E4[0]*E4[1]),
 'g2':lambda E3,E4:(E4[2]-E4[0]/E3[0]*E3[2])/(E4[1]-E4[0]/E3[0]*E3[1]),
 'g3':lambda E3,E4:(E3[2]-E3[0]*(E4[2]/E4[0]))/(E3[1]-E3[0]*(E4[1]/E4[0])),
 'g4':lambda E3,E4:(E4[2]-E4[0]*(E3[2]/E3[0]))/(E4[1]-E4[0]*(E3[1]/E3[0])),
 'n1':lambda E3,E4:(E3[2]/E3[0]-E4[2]/E4[0])/(E3[1]/E3[0]-E4[1]/E4[0]),
 'n2':lambda E3,E4:(E3[2]/E3[1]-E4[2]/E4[1])/(E3[0]/E3[1]-E4[0]/E4[1]) ,
 'inv':lambda E3,E4:(E3[2]*E4[0]-E4[2]*E3[0])*(1.0/(E3[1]*E4[0]-E4[1]*E3[0])),
}
if __name__=="__main__":
  for nm,f in S.items():
    m={}
    for bits,ps,r,o in C:
        x=[]
        for k in range(3):
            E3,E4=rows(ps,k)
            try: v=f(E3,E4)
            except ZeroDivisionError: v=None
            if nm=='n2' and v is not None:
                # n2 solves for e2 coordinate, not k: skip
                pass
            x.append(v)
        mm=m.setdefault(bits,[0,0,0]);
        for k in range(3): mm[k]+=x[k]==o[1][k]
    print(nm,m)
