import pickle, math
G=pickle.load(open('cgar.pkl','rb'))
s1=open('p1.py').read(); exec(s1[s1.index('import decimal'):s1.index('def ulp')])
for p1,p2,r1,r2,a in G[:15]:
    u1,v1,u2,v2=p1[0],p1[1],p2[0],p2[1]
    kk=(v2+r2)-(v1+r1); du=u2-u1; be=-du/kk
    n1=u1*u1+v1*v1; n2=u2*u2+v2*v2
    h=(n2-r2*r2)-(n1-r1*r1); al=h/(2*kk)
    r,x=exact(p1,p2,r1,r2)
    # given library x, what A would make x a root of A x^2 + B x + C (naive B,C, ref 2 and ref1)
    X=a[1][0]; R=a[2]
    out=[]
    for (u,v,rr) in ((u1,v1,r1),(u2,v2,r2)):
        B=2.0*(be*(al-v)-u)-2.0*be*(al+rr); C=u*u+(al-v)*(al-v)-(al+rr)*(al+rr)
        out.append(-(B*X+C)/(X*X) if X else None)
    print('kk %.2e be %.3g ok %d X %.6f R %.6f | exact x %.6f r %.6f | Aeff %s  1+be2 %r'%(kk,be,a[0],X,R,float(x),float(r),['%.3g'%z for z in out],(1+be*be)-be*be))
