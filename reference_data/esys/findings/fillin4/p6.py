import pickle, math
cases=pickle.load(open('c1.pkl','rb'))
cnt={}
for p1,p2,r1,r2,o in cases:
    u1,v1,u2,v2=p1[0],p1[1],p2[0],p2[1]; r=o[2]; x=o[1][0]
    n1=u1*u1+v1*v1; n2=u2*u2+v2*v2
    e0=0.5*((n2-(r2*r2-r1*r1))-n1); e1=r1-r2
    a=(u2-u1,v2-v1)
    # row2: a.x*X + a.y*Y = e0+e1 r ; line Y = r
    c={}
    c['fi']= (e0+e1*r - a[1]*r)/a[0] if a[0] else None
    c['N']= e0/a[0] + (e1-a[1])*r/a[0] if a[0] else None
    c['N2']= (e0 - a[1]*r + e1*r)/a[0] if a[0] else None
    c['par1p']=u1+math.sqrt((r+r1)**2-(r-v1)**2); c['par1m']=u1-math.sqrt((r+r1)**2-(r-v1)**2)
    c['par2p']=u2+math.sqrt((r+r2)**2-(r-v2)**2); c['par2m']=u2-math.sqrt((r+r2)**2-(r-v2)**2)
    for k,v in c.items(): cnt[k]=cnt.get(k,0)+(v==x)
print(len(cases),cnt)
