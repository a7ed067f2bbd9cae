import pickle, math
rows=pickle.load(open('/tmp/f9/cint.pkl','rb'))
grid=[k/64 for k in range(0,64*12+1)]
n=0
for c,good in rows:
    u1, v1, u2, v2, r1, r2, X, R, o = c
    iv=[]; start=None
    for i,gd in enumerate(good):
        if gd and start is None: start=grid[i]
        if not gd and start is not None: iv.append((start,grid[i-1])); start=None
    if start is not None: iv.append((start,grid[-1]))
    if not iv: continue
    cc=2*(abs(u1)+abs(u2))
    ok=any(a<=cc<=b for a,b in iv)
    if ok: continue
    print('u1 %+.3f u2 %+.3f v1 %.3f v2 %.3f r1 %.3f r2 %.3f X %+.3f R %.3f | 2(|u1|+|u2|)=%.3f | '%(u1,u2,v1,v2,r1,r2,X,R,cc), [(round(a,3),round(b,3)) for a,b in iv][:5])
    n+=1
    if n>25: break
