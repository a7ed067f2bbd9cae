import pickle,sys
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import *
c2=pickle.load(open('eq2.pkl','rb')); c3=pickle.load(open('eq3.pkl','rb'))
same=0; n=0
for ps,r,o in c2[:100]:
    o2=fillin2(*ps,r*0.7,r*0.7,r*0.7)
    if o2[0]: n+=1; same+= (o2[1][:2]==o[1][:2])
print('2d',same,n)
same=0; n=0
for ps,r,o in c3[:100]:
    o2=fillin3(*ps,r*0.7,r*0.7,r*0.7,r*0.7)
    if o2[0]: n+=1; same+= (o2[1]==o[1])
print('3d',same,n)
