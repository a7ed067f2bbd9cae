import pickle, math, decimal
exec(open('p9.py').read().split('for ref,v')[0])
s1=open('p1.py').read(); exec(s1[s1.index('import decimal'):s1.index('def ulp')])
for p1,p2,r1,r2,o in cases[:40]:
    r,x=exact(p1,p2,r1,r2)
    U=Dm(math.ulp(o[2]))
    el=float((Dm(o[2])-r)/U)
    cs=[]
    for ref in (1,2):
        try: c=cand(p1,p2,r1,r2,ref,0); cs.append(float((Dm(c[0])-r)/U))
        except Exception: cs.append(0)
    print('%10.1f '%el+' '.join('%10.1f'%z for z in cs))
