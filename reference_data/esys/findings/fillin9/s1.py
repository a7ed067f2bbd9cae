"""D-sign sensitivity in special families (X line and Y line)."""
import sys, random, collections; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
random.seed(1)
def g(a,b,k=256): return round(random.uniform(a,b)*k)/k
def L(p1,p2,D,r1,r2): return fillinwp2(p1+[0.0],p2+[0.0],[0.0,0.0,0.0],D+[0.0],r1,r2)
st=collections.Counter()
for fam in ('gen','du0','u0u0','kkpow2','kk0'):
  for it in range(300):
    u1,u2 = g(-2,2), g(-2,2); r1,r2 = g(0.3,1.5), g(0.3,1.5); v1 = g(0.1,2.5); v2 = g(0.1,2.5)
    if fam=='du0': u2=u1
    if fam=='u0u0': u1=u2=0.0
    if fam=='kkpow2': v2 = v1 + r1 - r2 + random.choice([0.25,0.5,1,-0.5,-0.25,2]);
    if fam=='kk0': v2 = v1 + r1 - r2
    if v2<=0: continue
    for lab,p1,p2,D,Dm in (('X',[u1,v1],[u2,v2],[1.0,0.0],[-1.0,0.0]),('Y',[v1,u1],[v2,u2],[0.0,1.0],[0.0,-1.0])):
        a = L(p1,p2,D,r1,r2); b = L(p1,p2,Dm,r1,r2)
        k=fam+' '+lab
        st[k+' okA']+=a[0]; st[k+' okB']+=b[0]
        if a[0] and b[0]:
            st[k+' both']+=1; st[k+' same']+= (a[1][:2]==b[1][:2] and a[2]==b[2])
for k in sorted(st): print(k, st[k])
