import pickle, math, decimal
G=pickle.load(open('cgar.pkl','rb'))
s1=open('p1.py').read(); exec(s1[s1.index('import decimal'):s1.index('def ulp')])
exec(open("s14.py").read().split("for name,f,VS")[0])

for p1,p2,r1,r2,a in G[:25]:
    r,x=exact(p1,p2,r1,r2)
    c=xq(p1,p2,r1,r2,(0,0))
    kk=(p2[1]+r2)-(p1[1]+r1)
    print('kk %.1e lib dx %.3g ulp ; stableX1 dx %.3g ulp; lib dr %.3g'%(kk,float((Dm(a[1][0])-x)/Dm(math.ulp(a[1][0]))),float((Dm(c[1])-x)/Dm(math.ulp(a[1][0]))) if c else 0,float(Dm(a[2])-r)))
