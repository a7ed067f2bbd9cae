import sys, random, math, mpmath
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillin2
mpmath.mp.dps=50
random.seed(11)
def q(x): return round(x*2**30)/2**30
for T in (0,1,4,16,64,256):
    errs=[]
    random.seed(11)
    for i in range(100):
        P=[[q(random.uniform(-1,1)),q(random.uniform(-1,1))] for _ in range(3)]
        r=q(random.uniform(0.05,0.3))
        P=[[x[0]+T,x[1]+T] for x in P]
        o=fillin2(P[0]+[0.0],P[1]+[0.0],P[2]+[0.0],r,r,r)
        if not o[0]: continue
        M=[mpmath.mpf(o[1][0]),mpmath.mpf(o[1][1])]
        d=mpmath.sqrt((M[0]-P[0][0])**2+(M[1]-P[0][1])**2)-r
        errs.append(abs(float((o[2]-d)/math.ulp(o[2]))))
    errs.sort()
    print(T,len(errs),'median %.2f  90%% %.2f max %.2f'%(errs[len(errs)//2],errs[int(len(errs)*.9)],errs[-1]))
