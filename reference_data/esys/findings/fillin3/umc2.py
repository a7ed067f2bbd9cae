# centre given the library's r, with the radius part of the rhs as its own Cramer numerator Nr
import pickle, math, sys, itertools
sys.path.insert(0,'../fillin2')
from vec import load
RAD=[lambda r1,rj:0.5*(r1*r1-rj*rj), lambda r1,rj:-0.5*(rj*rj-r1*r1), lambda r1,rj:0.5*((r1-rj)*(r1+rj)),
     lambda r1,rj:0.5*(r1*r1)-0.5*(rj*rj), lambda r1,rj:(r1-rj)*(0.5*(r1+rj)), lambda r1,rj:(r1*r1-rj*rj)]
def cen(P,rs,rv,R,mv):
    (x1,y1),(x2,y2),(x3,y3)=P; r1,r2,r3=rs
    n=[x*x+y*y for x,y in P]
    ax,ay,cx,cy=x2-x1,y2-y1,x3-x1,y3-y1
    e0=0.5*(n[1]-n[0]); f0=0.5*(n[2]-n[0]); e1=r1-r2; f1=r1-r3
    g2=RAD[rv](r1,r2); g3=RAD[rv](r1,r3)
    D=ax*cy-ay*cx
    N0=(e0*cy-ay*f0,ax*f0-e0*cx); N1=(e1*cy-ay*f1,ax*f1-e1*cx); Nr=(g2*cy-ay*g3,ax*g3-g2*cx)
    if rv==5: Nr=(0.5*Nr[0],0.5*Nr[1])
    out=[]
    for i in range(2):
        if mv==0: out.append((N0[i]+Nr[i])/D+N1[i]*R/D)
        if mv==1: out.append(N0[i]/D+Nr[i]/D+N1[i]*R/D)
        if mv==2: out.append(N0[i]/D+(Nr[i]+N1[i]*R)/D)
        if mv==3: out.append(N0[i]/D+(Nr[i]/D+N1[i]*R/D))
        if mv==4: out.append((N0[i]+Nr[i]+N1[i]*R)/D)
        if mv==5: out.append(N0[i]/D+(N1[i]*R/D+Nr[i]/D))
        if mv==6: out.append((N0[i]/D+N1[i]*R/D)+Nr[i]/D)
    return tuple(out)
u1=pickle.load(open('u1.pkl','rb'))
vec=[([(i[0],i[1]),(i[3],i[4]),(i[6],i[7])],i[9:12],(1,(o[0],o[1]),o[3])) for k,i,ok,o in load('fillin2d') if ok]
for rv,mv in itertools.product(range(6),range(7)):
    row=[]
    for name,S in (('u1_0',u1[0]),('u1_1',u1[1]),('u1_2',u1[2]),('vec',vec)):
        m=sum(cen(P,rs,rv,o[2],mv)==tuple(o[1][:2]) for P,rs,o in S)
        row.append('%s %d'%(name,m))
    print(rv,mv,row,flush=True)
