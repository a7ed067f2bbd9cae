"""Y line: y = u_i + ((Y0 - u_i) + Y1*x): which disc? rules"""
import pickle, collections, math
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
st=collections.Counter()
for (cl,yc), L in D.items():
    if yc=='pq': continue
    for c, res in L[:2500]:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        P1=(v1,u1); P2=(v2,u2)
        a=(P2[0]-P1[0],P2[1]-P1[1]); n1=P1[0]*P1[0]+P1[1]*P1[1]; n2=P2[0]*P2[0]+P2[1]*P2[1]
        e0=0.5*(((n2-n1)-r2*r2)+r1*r1); e1=r1-r2; Ax=a[0]-e1; Ay=a[1]
        Y0=e0/Ay; Y1=-Ax/Ay
        for sg in (1.0,-1.0):
            ol=res['Y',sg]
            if not ol[0]: continue
            x=ol[1][0]; yl=ol[1][1]
            f1=u1+((Y0-u1)+Y1*x); f2=u2+((Y0-u2)+Y1*x); fr=Y0+Y1*x
            k=yc+' '; st[k+'n']+=1
            st[k+'1or2']+= yl in (f1,f2); st[k+'1or2orrow']+= yl in (f1,f2,fr)
            st[k+'f1==f2']+= f1==f2
            for nm,cond in (('sg*u1>sg*u2',sg*u1>sg*u2),('|u1|>|u2|',abs(u1)>abs(u2)),('sg*u1>0',sg*u1>0),('sg*u2>0',sg*u2>0)):
                st[k+nm+'->1'] += yl == (f1 if cond else f2)
for k in sorted(st): print(k, st[k])
