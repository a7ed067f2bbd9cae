import sys, itertools
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin5')
from common import *
src=open('/tmp/f6/uneq5.py').read()
exec(src[src.index('def parts'):src.index("E1={")])
def mk(order,kind):
    def f(nj,n1,rj,r1):
        t={'nj':nj,'n1':-n1,'rj':-(rj*rj),'r1':r1*r1}
        v=[t[o] for o in order]
        if kind=='fold': s=((v[0]+v[1])+v[2])+v[3]
        else: s=(v[0]+v[1])+(v[2]+v[3])
        return 0.5*s
    return f
bits=28
def rgen(rnd): return [q(rnd.uniform(0.05,0.3),bits) for _ in range(4)]
C=gen(300,40+bits,bits=bits,eqr=False,rgen=rgen)
res=[]
for order in itertools.permutations(['nj','n1','rj','r1']):
    for kind in ('fold','pair'):
        ef=mk(order,kind); m=0
        for ps,rs,o in C:
            r=o[2]
            m+=all((lambda N0,N1,D: N0/D+(N1/D)*r)(*parts(ps,rs,k,ef,lambda rj,r1:r1-rj))==o[1][k] for k in range(3))
        res.append((m,order,kind))
res.sort(reverse=True)
for x in res[:6]: print(x)
