import pickle,sys,random
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import *
random.seed(9)
def q(x): return round(x*2**40)/2**40
for dim in (2,3):
  same=0; n=0; samer=0
  for t in range(200):
    k=dim+1 if dim==3 else 3
    ps=[[q(random.uniform(-1,1)) for _ in range(dim)]+([0.0] if dim==2 else []) for _ in range(k)]
    r=0.2
    f=fillin3 if dim==3 else fillin2
    o=f(*ps,*([r]*k))
    if not o[0]: continue
    T=[1.0,2.0,4.0]
    ps2=[[p[i]+T[i] if i<dim else 0.0 for i in range(3)] for p in ps]
    o2=f(*ps2,*([r]*k))
    n+=1; same+=all(o2[1][i]-T[i]==o[1][i] for i in range(dim)); samer+=o2[2]==o[2]
  print(dim,same,samer,n)
