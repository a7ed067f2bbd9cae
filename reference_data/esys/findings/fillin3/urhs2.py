import pickle
from urhs import fill2, NV
S=pickle.load(open('ucr.pkl','rb'))
for v in range(NV):
    row=[]
    for w,cs in S.items():
        mr=m=0
        for P,rs,o in cs:
            c=fill2(P,rs,v)
            if c is None: continue
            mr+=c[0]==o[2]; m+=(c[0]==o[2] and c[1]==tuple(o[1][:2]))
        row.append('w%d r %d all %d'%(w,mr,m))
    print(v,row)
