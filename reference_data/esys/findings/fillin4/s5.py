import pickle, math, decimal
exec(open('s1.py').read().split('res=[]')[0])
s1=open('p1.py').read(); exec(s1[s1.index('import decimal'):s1.index('def ulp')])
cs=pickle.load(open('cpk.pkl','rb'))
rows=[]
for p1,p2,r1,r2,R,gx,T in cs:
    if T!=256.0: continue
    r,x=exact(p1,p2,r1,r2)
    c=cand(p1,p2,r1,r2,(1,1,0,0,0,0))
    kk=(p2[1]+r2)-(p1[1]+r1); du=p2[0]-p1[0]
    rows.append((float(Dm(R)-r),float(Dm(c[0])-r) if c else 9,kk,du,-du/kk))
rows.sort(key=lambda t:abs(t[4]))
for r in rows[::4]: print(' '.join('%10.3g'%z for z in r))
