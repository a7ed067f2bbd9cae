"""Y line: y from the radical line of the two circles (P_i, r + r_i) at r = lib x (squares kept), several orders"""
import pickle, collections, math, itertools
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
st=collections.Counter()
for (cl,yc), L in D.items():
    if yc=='pq': continue
    for c, res in L[:1500]:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        P1=(v1,u1); P2=(v2,u2)
        a=(P2[0]-P1[0],P2[1]-P1[1]); n1=P1[0]**2+P1[1]**2; n2=P2[0]**2+P2[1]**2
        for sg in (1.0,-1.0):
            ol=res['Y',sg]
            if not ol[0]: continue
            x=ol[1][0]; yl=ol[1][1]
            R1=x+r1; R2=x+r2
            fs={}
            fs['A']=(0.5*((n2-n1)-(R2*R2-R1*R1)) - a[0]*x)/a[1]
            fs['B']=(0.5*(((n2-n1)-R2*R2)+R1*R1) - a[0]*x)/a[1]
            fs['C']=(0.5*((n2-R2*R2)-(n1-R1*R1)) - a[0]*x)/a[1]
            fs['D']=((0.5*((n2-n1)-(R2*R2-R1*R1))) - a[0]*x)/a[1]
            fs['E']=(0.5*(((n2-n1)-R2*R2)+R1*R1) - x*a[0])/a[1]
            fs['F']=((((n2-n1)-R2*R2)+R1*R1) - 2*a[0]*x)/(2*a[1])
            fs['G']=(0.5*((n2-R2*R2)-(n1-R1*R1)) - a[0]*x)/a[1]
            # full circle difference incl. x^2 terms: |M-P|^2 = R^2 -> 2 a.M = n2-n1 - R2^2 + R1^2
            fs['H']=((((n2-n1)-R2*R2)+R1*R1)*0.5 - a[0]*x)/a[1]
            k=yc+' '; st[k+'n']+=1
            hit=[f for f,v in fs.items() if v==yl]
            for f in hit: st[k+f]+=1
            st[k+'any']+=bool(hit)
for k in sorted(st): print(k, st[k])
