import pickle, math, decimal
src=open('p2.py').read().split('for name,f')[0]; exec(src)
s1=open('p1.py').read(); exec(s1[s1.index('import decimal'):s1.index('def ulp')])
for p1,p2,r1,r2,o in cases[:40]:
    r,x=exact(p1,p2,r1,r2)
    c=candX(p1,p2,r1,r2,1)
    k1=p1[1]+r1;k2=p2[1]+r2
    el=float((Dm(o[2])-r)/Dm(math.ulp(o[2]))); ec=float((Dm(c[0])-r)/Dm(math.ulp(o[2])))
    print('%9.2f %9.2f  k2-k1=%7.4f u1-u2=%7.4f r=%.3f x=%.3f'%(el,ec,k2-k1,p1[0]-p2[0],r,x))
