import sys, random, pickle
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import *
random.seed(7)
cases=[]
while len(cases)<300:
    ps=[[random.uniform(-1,1),random.uniform(-1,1),0.0] for _ in range(3)]
    r=random.uniform(0.05,0.3)
    o=fillin2(*ps,r,r,r)
    if o[0]: cases.append((ps,r,o))
pickle.dump(cases,open('eq2.pkl','wb'))
cases=[]
random.seed(8)
while len(cases)<300:
    ps=[[random.uniform(-1,1) for _ in range(3)] for _ in range(4)]
    r=random.uniform(0.05,0.3)
    o=fillin3(*ps,r,r,r,r)
    if o[0]: cases.append((ps,r,o))
pickle.dump(cases,open('eq3.pkl','wb'))
