import pickle,itertools
exec(open('s1.py').read().split('res=[]')[0])
cs=pickle.load(open('cpk.pkl','rb'))
res=[]
for V in itertools.product(range(5),range(2),range(5),range(4),range(2),range(2)):
    m=mx=0
    for p1,p2,r1,r2,R,gx,T in cs:
        try: c=cand(p1,p2,r1,r2,V)
        except ZeroDivisionError: c=None
        if c is None: continue
        m+=c[0]==R; mx+=(c[1]-T==gx)
    res.append((m,mx,V))
res.sort(reverse=True); print(len(cs)); [print(r) for r in res[:8]]
