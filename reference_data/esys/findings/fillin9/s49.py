"""X line du=0 u!=0: misses of x = u1 + x0; error pattern vs u1, x0"""
import pickle, math, collections
cases = pickle.load(open('/tmp/f7/du0u.pkl','rb'))
n=0; st=collections.Counter()
for cs in cases:
    u1, v1, u2, v2, r1, r2, o, o0 = cs
    ok,x,y,r = o
    n1=u1*u1+v1*v1; n2=u2*u2+v2*v2
    e0=0.5*(((n2-n1)-r2*r2)+r1*r1); kk=(v2-v1)-(r1-r2)
    Y0=e0/kk; S=Y0+r1
    qc0=(Y0*Y0+(v1*v1-2*(v1*Y0)))-S*S; x0=-math.sqrt(-4*qc0)/2
    c=u1+x0
    e=(x-c)/math.ulp(c)
    st[(round(e), 'u1>0' if u1>0 else 'u1<0', 'x<0' if c<0 else 'x>0')]+=1
    if n<20 and e!=0: print('u1 %.4f x0 %.4f x %.4f err %.2f ulp(x); ulp(u1)/ulp(x)=%g ulp(x0)/ulp(x)=%g'%(u1,x0,x,e,math.ulp(u1)/math.ulp(c),math.ulp(x0)/math.ulp(c))); n+=1
for k in sorted(st): print(k, st[k])
