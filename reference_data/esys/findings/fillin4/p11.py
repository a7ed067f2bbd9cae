import pickle, math, decimal
cases=pickle.load(open('c1.pkl','rb'))
src=open('/work/main/reference_data/esys/findings/fillin3/wp2.py').read()
exec(src[src.index('def cand'):src.index('for nv,sv')])
s1=open('p1.py').read(); exec(s1[s1.index('import decimal'):s1.index('def ulp')])
for p1,p2,r1,r2,o in cases[:40]:
    r,x=exact(p1,p2,r1,r2)
    U=Dm(math.ulp(o[2]))
    el=float((Dm(o[2])-r)/U)
    cs=[]
    for refv in (0,1):
        try: c=cand(p1,p2,(0.0,0.0),(1.0,0.0),r1,r2,0,1,refv,0); cs.append(float((Dm(c[0])-r)/U))
        except Exception: cs.append(0)
    print('%10.1f '%el+' '.join('%10.1f'%z for z in cs))
