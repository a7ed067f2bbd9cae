"""Y line: y (along) from the two-parabola quadratic in the along coordinate"""
import pickle, collections, math
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
st=collections.Counter()
def roots(A,B,C):
    if A==0: return [-C/B] if B else []
    d=B*B-4*A*C
    if not d>=0: return []
    s=math.sqrt(d); return [(-B-s)/(2*A),(-B+s)/(2*A)]
for (cl,yc), L in D.items():
    for c, res in L[:1500]:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        # Y line: along = y = u, normal = x = v
        k1=v1+r1; k2=v2+r2
        cands=[]
        for cf in range(2):
            if cf==0: c1=(u1*u1+v1*v1)-r1*r1; c2=(u2*u2+v2*v2)-r2*r2
            else: c1=u1*u1+(v1*v1-r1*r1); c2=u2*u2+(v2*v2-r2*r2)
            cands+=roots(k2-k1, -2*(k2*u1-k1*u2), k2*c1-k1*c2)
            cands+=roots(k2-k1, 2*(k1*u2-k2*u1), k2*c1-k1*c2)
        for sg in (1.0,-1.0):
            ol=res['Y',sg]
            if not ol[0]: continue
            k=yc+' '; st[k+'n']+=1; st[k+'y in cands']+= ol[1][1] in cands; st[k+'y exact']+= ol[1][1]==X
for k in sorted(st): print(k, st[k])
