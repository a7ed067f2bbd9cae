import pickle, math, decimal
exec(open('s1.py').read().split('res=[]')[0])
s1=open('p1.py').read(); exec(s1[s1.index('import decimal'):s1.index('def ulp')])
cs=sets['T'][200:]
L=[];Cn={}
for p1,p2,r1,r2,R,gx,T in cs:
    r,x=exact(p1,p2,r1,r2)
    L.append(abs(float(Dm(R)-r)))
    for V in ((0,1,0,0,0,0),(1,1,0,0,0,0),(0,0,0,0,0,0),(2,0,1,2,0,0)):
        try: c=cand(p1,p2,r1,r2,V)
        except ZeroDivisionError: c=None
        Cn.setdefault(V,[]).append(abs(float(Dm(c[0])-r)) if c else 0)
def q(v): v=sorted(v); return '%.2e %.2e %.2e'%(v[len(v)//2],v[int(.9*len(v))],v[-1])
print('lib',q(L))
for k,v in Cn.items(): print(k,q(v))
import numpy as np
for k,v in Cn.items():
    a=np.log(np.array(L)+1e-30); b=np.log(np.array(v)+1e-30); m=(a>-60)&(b>-60); print(k,np.corrcoef(a[m],b[m])[0,1])
print()
rows=[]
for (p1,p2,r1,r2,R,gx,T),l,c in zip(cs,L,Cn[(0,1,0,0,0,0)]):
    kk=(p2[1]+r2)-(p1[1]+r1); du=p2[0]-p1[0]
    if c>0 and l>0 and kk: rows.append((l/c,-du/kk,du,kk,l,c))
rows.sort(key=lambda t:abs(t[1]))
for r in rows[::8]: print(' '.join('%9.3g'%z for z in r))
