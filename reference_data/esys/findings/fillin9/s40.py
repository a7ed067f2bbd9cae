"""Y line: y relative to a disc: y = u_i + (Yi + Y1*(x - v_i)), Yi the row relative to P_i (several forms)"""
import pickle, collections, math
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
st=collections.Counter()
for (cl,yc), L in D.items():
    if yc=='pq': continue
    for c, res in L[:1500]:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        P1=(v1,u1); P2=(v2,u2)
        a=(P2[0]-P1[0],P2[1]-P1[1]); n1=P1[0]**2+P1[1]**2; n2=P2[0]**2+P2[1]**2
        e0=0.5*(((n2-n1)-r2*r2)+r1*r1); e1=r1-r2; Ax=a[0]-e1; Ay=a[1]
        Y0=e0/Ay; Y1=-Ax/Ay
        # relative to P1: row a.(M-P1) = f0 + e1 r ; f0 = 0.5*((|a|^2 - r2^2) + r1^2) ... with r = x
        f0=0.5*(((a[0]*a[0]+a[1]*a[1])-r2*r2)+r1*r1)
        for sg in (1.0,-1.0):
            ol=res['Y',sg]
            if not ol[0]: continue
            x=ol[1][0]; yl=ol[1][1]
            fs={}
            # relative to P1, x-offset: (M-P1) = (x - v1, w); A.(M-P1) = f0 - e1*v1 ... use A=(Ax,Ay): Ax*(x-v1) + Ay*w = f0 - e1*v1
            g0=f0-e1*v1
            fs['p1a']=u1+((g0-Ax*(x-v1))/Ay)
            fs['p1b']=u1+(g0/Ay+Y1*(x-v1))
            fs['p1c']=u1+((g0/Ay)+(-Ax/Ay)*(x-v1))
            # relative to P2
            h0=-0.5*(((a[0]*a[0]+a[1]*a[1])-r1*r1)+r2*r2)   # A.(M-P2) = h0 - e1*v2 ?
            g2=h0-e1*v2
            fs['p2a']=u2+((g2-Ax*(x-v2))/Ay)
            fs['p2b']=u2+(g2/Ay+Y1*(x-v2))
            fs['row']=Y0+Y1*x
            k=yc+' '; st[k+'n']+=1
            for f,v in fs.items(): st[k+f]+= v==yl
for k in sorted(st): print(k, st[k])
