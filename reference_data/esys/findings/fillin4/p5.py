import pickle, math, decimal
src=open('p2.py').read().split('for name,f')[0]; exec(src)
s1=open('p1.py').read(); exec(s1[s1.index('import decimal'):s1.index('def ulp')])
rows=[]
for p1,p2,r1,r2,o in cases:
    r,x=exact(p1,p2,r1,r2)
    k1=p1[1]+r1;k2=p2[1]+r2
    be=(k2-k1)/(p1[0]-p2[0]) if p1[0]!=p2[0] else 99
    el=float((Dm(o[2])-r)/Dm(math.ulp(o[2]))); ex=float((Dm(o[1][0])-x)/Dm(math.ulp(o[1][0])))
    rows.append((abs(be),el,ex))
rows.sort()
for b,el,ex in rows[:60]: print('%8.5f %10.1f %10.1f %8.2f %8.2f'%(b,el,ex,abs(el)*b,abs(el)*b*b))
