"""fit c = a|u1| + b|u2| (+ k|du|) to the feasible c sets"""
import pickle, math, collections, itertools
rows=pickle.load(open('/tmp/f9/cint.pkl','rb'))
def member(cv, good):
    i=round(cv*64)
    if abs(cv*64-i)>1e-9: 
        # interpolate: require both neighbours good
        i0=int(math.floor(cv*64)); return 0<=i0<len(good)-1 and good[i0] and good[i0+1]
    return 0<=i<len(good) and good[i]
res=[]
for a,b in itertools.product([x/4 for x in range(0,17)],repeat=2):
    for k in (0,0.5,1,2,-0.5,-1):
        n=sum(member(a*abs(c[0])+b*abs(c[2])+k*abs(c[2]-c[0]),g) for c,g in rows)
        res.append((n,a,b,k))
res.sort(reverse=True)
print(res[:15])
# also signed forms with sigma: t-coordinates: (c in terms of sigma*u) -> check using sign of u relative to D+: rows store D+ and D- jointly so only |.| forms are consistent
