import pickle
from fractions import Fraction as Fr
from t22 import C, rows, S
stat={}
for bits,ps,r,o in C:
    if bits!=8: continue
    for k in range(3):
        E3,E4=rows(ps,k)
        N=E3[2]*E4[0]-E4[2]*E3[0]; D=E3[1]*E4[0]-E4[1]*E3[0]
        Ne=Fr(E3[2])*Fr(E4[0])-Fr(E4[2])*Fr(E3[0]); De=Fr(E3[1])*Fr(E4[0])-Fr(E4[1])*Fr(E3[0])
        key=(Fr(N)==Ne, Fr(D)==De, N/D==o[1][k])
        stat[key]=stat.get(key,0)+1
print('Nexact Dexact match')
for k,v in sorted(stat.items()): print(k,v)
