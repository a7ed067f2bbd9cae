# centre given the library's r: which rhs / centre formula reproduces M?
import pickle, math, sys
sys.path.insert(0,'../fillin2')
from vec import load
from urhs import rhs, NV
def cen(P,rs,v,R,mv):
    (x1,y1),(x2,y2),(x3,y3)=P; r1,r2,r3=rs
    n=[x*x+y*y for x,y in P]
    ax,ay,cx,cy=x2-x1,y2-y1,x3-x1,y3-y1
    e0=rhs(n[1],n[0],r2,r1,v); f0=rhs(n[2],n[0],r3,r1,v); e1=r1-r2; f1=r1-r3
    D=ax*cy-ay*cx
    N0=(e0*cy-ay*f0,ax*f0-e0*cx); N1=(e1*cy-ay*f1,ax*f1-e1*cx)
    if mv==0: return tuple(N0[i]/D+N1[i]*R/D for i in range(2))
    if mv==1: return tuple((N0[i]+N1[i]*R)/D for i in range(2))
    if mv==2: return tuple(N0[i]/D+(N1[i]/D)*R for i in range(2))
    if mv==3:
        e=e0+e1*R; f=f0+f1*R; return ((e*cy-ay*f)/D,(ax*f-e*cx)/D)
    if mv==4: return tuple(N0[i]/D+N1[i]*(R/D) for i in range(2))
    if mv==5: return tuple(N0[i]/D+R*N1[i]/D for i in range(2))
u1=pickle.load(open('u1.pkl','rb'))
vec=[([(i[0],i[1]),(i[3],i[4]),(i[6],i[7])],i[9:12],(1,(o[0],o[1]),o[3])) for k,i,ok,o in load('fillin2d') if ok]
for v in (0,2,3,4,8):
    for mv in range(6):
        row=[]
        for name,S in (('u1_0',u1[0]),('u1_1',u1[1]),('u1_2',u1[2]),('vec',vec)):
            m=sum(cen(P,rs,v,o[2],mv)==tuple(o[1][:2]) for P,rs,o in S)
            row.append('%s %d'%(name,m))
        print(v,mv,row)
