import pickle, sys
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
cases=pickle.load(open('c1.pkl','rb'))
out=[]
for T in (64.0,256.0):
    for p1,p2,r1,r2,o in cases:
        o2=fillinwp2(p1,p2,[-T,0,0],[1,0,0],r1,r2)
        if o2[0]: out.append(([p1[0]+T,p1[1],0.0],[p2[0]+T,p2[1],0.0],r1,r2,(o2[1][0]+T,o2[1][1],0.0) ,o2[2], o2[1][0]))
pickle.dump(out,open('c256.pkl','wb')); print(len(out))
