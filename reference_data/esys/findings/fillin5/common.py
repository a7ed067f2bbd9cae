import sys, random, math
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillin3
def n2(p): return p[0]*p[0]+p[1]*p[1]+p[2]*p[2]
def q(x,b): return round(x*2**b)/2**b
def gen(n,seed,bits=None,T=0.0,eqr=True,rgen=None):
    rnd=random.Random(seed); C=[]
    while len(C)<n:
        ps=[[random_c(rnd,bits)+T for _ in range(3)] for _ in range(4)]
        if eqr:
            r=rnd.uniform(0.05,0.3); rs=[r]*4
        else:
            rs=rgen(rnd)
        o=fillin3(*ps,*rs)
        if not o[0]: continue
        C.append((ps,rs,o))
    return C
def random_c(rnd,bits):
    x=rnd.uniform(-1,1)
    return x if bits is None else q(x,bits)
