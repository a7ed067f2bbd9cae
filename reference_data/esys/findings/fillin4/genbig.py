import pickle, sys, random
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
cases=pickle.load(open('c1.pkl','rb'))
out=[]
for T in (0.0,1024.0,4096.0):
    for p1,p2,r1,r2,o in cases[:150]:
        o2=fillinwp2(p1,p2,[-T,0,0],[1,0,0],r1,r2)
        if o2[0]: out.append(([p1[0]+T,p1[1],0.0],[p2[0]+T,p2[1],0.0],r1,r2,o2[2],o2[1][0],T))
pickle.dump(out,open('cbig.pkl','wb')); print(len(out))
