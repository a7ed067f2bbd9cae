# the general candidate (urhs.fill2) on the equal-radius sets, per rhs form
import pickle
from urhs import fill2
eqT=pickle.load(open('eqT.pkl','rb')); cp=pickle.load(open('cp.pkl','rb'))
for v in (0,3,4,5):
    row=[]
    for name,S in (('T0',eqT[0.0]),('T16',eqT[16.0]),('T256',eqT[256.0]),('cp256',cp[256.0])):
        m=0
        for P,r,o in S:
            c=fill2(P,[r,r,r],v)
            m+=c is not None and c[0]==o[2] and c[1]==tuple(o[1][:2])
        row.append('%s %d'%(name,m))
    print(v,row)
