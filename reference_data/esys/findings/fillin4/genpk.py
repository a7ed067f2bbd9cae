import pickle, sys, random
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
random.seed(21)
g=2.0**-8; out=[]
while len(out)<400:
    T=random.choice((0.0,0.0,64.0,256.0))
    p1=[random.randint(-200,200)*g, random.randint(30,200)*g,0.0]
    r1=random.randint(5,100)*g
    kk=random.choice((1,-1))*2.0**-random.randint(1,6)
    r2=random.randint(5,100)*g
    y2=p1[1]+r1+kk-r2
    if y2<=r2: continue
    p2=[random.randint(-200,200)*g,y2,0.0]
    if p2[0]==p1[0]: continue
    o=fillinwp2(p1,p2,[-T,0,0],[1,0,0],r1,r2)
    if o[0]: out.append(([p1[0]+T,p1[1],0.0],[p2[0]+T,p2[1],0.0],r1,r2,o[2],o[1][0],T))
pickle.dump(out,open('cpk.pkl','wb'))
