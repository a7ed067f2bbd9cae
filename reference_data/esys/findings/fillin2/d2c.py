import sys, random, math, pickle
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillin2
random.seed(3)
def gen(mode,N=300):
    T=[]
    while len(T)<N:
        p1=[random.randint(-8,8)/8,random.randint(-8,8)/8]
        a,b,c,d=[random.randint(-12,12)/8 for _ in range(4)]
        det=a*d-b*c
        if det==0 or math.log2(abs(det))%1: continue
        p2=[p1[0]+a,p1[1]+b]; p3=[p1[0]+c,p1[1]+d]
        if mode=='eq': r=random.uniform(0.05,0.5); rs=[r,r,r]
        elif mode=='r1': rs=[random.uniform(0.05,0.5)]+[random.randint(1,16)/32 for _ in range(2)]
        elif mode=='r2': rs=[random.randint(1,16)/32, random.uniform(0.05,0.5), random.randint(1,16)/32]
        elif mode=='r3': rs=[random.randint(1,16)/32, random.randint(1,16)/32, random.uniform(0.05,0.5)]
        o=fillin2(p1+[0.0],p2+[0.0],p3+[0.0],*rs)
        if o[0]: T.append((p1,p2,p3,rs,o))
    return T
pickle.dump({m:gen(m) for m in ('eq','r1','r2','r3')},open('d2c.pkl','wb'))
