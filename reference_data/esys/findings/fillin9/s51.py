"""X line du=0 u!=0: what s (=sqrt d) / d does the library need? compare with transplant, exact"""
import pickle, math, collections
from fractions import Fraction as F
cases = pickle.load(open('/tmp/f7/du0u.pkl','rb'))
st=collections.Counter(); n=0
for cs in cases:
    u1, v1, u2, v2, r1, r2, o, o0 = cs
    ok,x,y,r = o
    n1=u1*u1+v1*v1; n2=u2*u2+v2*v2
    e0=0.5*(((n2-n1)-r2*r2)+r1*r1); kk=(v2-v1)-(r1-r2)
    Y0=e0/kk; S=Y0+r1
    qc=(Y0*Y0+(n1-2*(v1*Y0)))-S*S; qb=-2*u1; d=qb*qb-4*qc; s=math.sqrt(d)
    # library s range: x = fl(fl(2u1 - s)/2) -> s_needed approx 2u1 - 2x
    sn = 2*u1 - 2*x
    k = round((sn - s)/math.ulp(s))
    # exact qc with exact Y0 (rational)
    Y0e=F(e0)/F(kk); qce=(Y0e*Y0e+(F(n1)-2*F(v1)*Y0e))-(Y0e+F(r1))**2
    de=F(qb)**2-4*qce
    kd = float((F(sn)**2 - F(d))/F(math.ulp(d)))
    kde= float((de - F(d))/F(math.ulp(d)))
    st[('s shift',k)]+=1
    if n<25 and k!=0: print('u1 %.3f x %.4f  s shift %d ulp(s); needed d - d_T = %.2f ulp(d); exact d - d_T = %.2f ulp(d); Y0 exact? %s'%(u1,x,k,kd,kde, F(Y0)==Y0e)); n+=1
print(sorted(st.items()))
print('----')
for cs in cases[:40]:
    u1, v1, u2, v2, r1, r2, o, o0 = cs
    ok,x,y,r = o
    n1=u1*u1+v1*v1; n2=u2*u2+v2*v2
    e0=0.5*(((n2-n1)-r2*r2)+r1*r1); kk=(v2-v1)-(r1-r2)
    Y0=e0/kk; S=Y0+r1
    qc=(Y0*Y0+(n1-2*(v1*Y0)))-S*S; qb=-2*u1; d=qb*qb-4*qc; s=math.sqrt(d)
    sn = 2*u1 - 2*x; k = round((sn - s)/math.ulp(s))
    print('k %4d  u1 %.3f v1 %.3f v2 %.3f r1 %.3f r2 %.3f kk %.4f Y0 %.3f S %.3f d %.3f x %.3f'%(k,u1,v1,v2,r1,r2,kk,Y0,S,d,x))
