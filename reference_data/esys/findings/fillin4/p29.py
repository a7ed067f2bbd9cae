import pickle, math, decimal
s1=open('p1.py').read(); exec(s1[s1.index('import decimal'):s1.index('def ulp')])
cases=pickle.load(open('c1.pkl','rb'))
rows=[]
for p1,p2,r1,r2,o in cases:
    r,x=exact(p1,p2,r1,r2)
    e=float(Dm(o[2])-r)
    u1,v1,u2,v2=p1[0],p1[1],p2[0],p2[1]
    k1=v1+r1;k2=v2+r2;c1=u1*u1+v1*v1-r1*r1;c2=u2*u2+v2*v2-r2*r2
    A=k2-k1;B=-2*(k2*u1-k1*u2);C=k2*c1-k1*c2
    xs=[(-B-math.sqrt(B*B-4*A*C))/(2*A),(-B+math.sqrt(B*B-4*A*C))/(2*A)] if A else [-C/B]
    rs=[(z*z-2*u1*z+c1)/(2*k1) for z in xs]
    rows.append((abs(e),e,p1[:2],p2[:2],r1,r2,float(x),float(r),xs,rs))
rows.sort(reverse=True)
for R in rows[:12]:
    print('%.2e'%R[1],R[2],R[3],R[4],R[5],'x=%.4f r=%.4f'%(R[6],R[7]),'xs',['%.3f'%z for z in R[8]],'rs',['%.3f'%z for z in R[9]])
