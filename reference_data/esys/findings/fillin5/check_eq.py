# the found equal-radius linear recipe (rhs12.py v=4) on the 300 generic cases of fam1 (seed 11) and shifted T=16
from common import *
from rhs12 import lin
for T in (0.0,16.0):
    C=gen(300,11,T=T); m=[0,0,0,0]
    for ps,rs,o in C:
        e=[lin(ps,k,4)==o[1][k] for k in range(3)]
        for k in range(3): m[k]+=e[k]
        m[3]+=all(e)
    print('T',T,m,'of',len(C))
