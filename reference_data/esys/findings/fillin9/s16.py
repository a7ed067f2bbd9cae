"""Y line: forms for the library's y given the library's x (class p and n, both D)"""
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
            fs={'row':Y0+Y1*x,'cram':(e0-Ax*x)/Ay,'split':Y0-(Ax*x)/Ay,
                'rel1':u1+((Y0-u1)+Y1*x),'rel2':u2+((Y0-u2)+Y1*x),
                'c1p':u1+math.sqrt(max(0,(x+r1)**2-(x-v1)**2)),'c1m':u1-math.sqrt(max(0,(x+r1)**2-(x-v1)**2)),
                'c2p':u2+math.sqrt(max(0,(x+r2)**2-(x-v2)**2)),'c2m':u2-math.sqrt(max(0,(x+r2)**2-(x-v2)**2)),
                'cramB':(e0+e1*x-a[0]*x)/Ay, 'cramC':((e0+e1*x)-a[0]*x)/Ay, 'cramD':(e0-(a[0]*x-e1*x))/Ay,
                'cramE':(e0+(e1*x-a[0]*x))/Ay}
            k=yc+' '; st[k+'n']+=1
            hit=[f for f,v in fs.items() if v==yl]
            for f in hit: st[k+f]+=1
            st[k+'any']+=bool(hit)
for k in sorted(st): print(k, st[k])
