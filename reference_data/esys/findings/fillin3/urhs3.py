import pickle
from urhs import fill2
S=pickle.load(open('upe.pkl','rb'))
for v in (0,2,3,4,7):
    row=[]
    for w,cs in S.items():
        mr=m=0
        for P,rs,o in cs:
            c=fill2(P,rs,v)
            if c is None: continue
            mr+=c[0]==o[2]; m+=(c[0]==o[2] and c[1]==tuple(o[1][:2]))
        row.append('odd%d r %d all %d'%(w,mr,m))
    print(v,row)
