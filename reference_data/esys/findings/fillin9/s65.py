"""root / output forms with bf=2 in the shifted model"""
import collections, itertools, sys
sys.argv=['x']
exec(open('s64.py').read().split('res=[]')[0])
res=[]
for rf,of,mf,af in itertools.product(range(3),range(2),range(2),range(2)):
    st=collections.Counter()
    for kind,p1,p2,Q,Dv,r1,r2,c,r in vec+ex:
        o=wp2(p1,p2,Q,Dv,r1,r2,2,0,af,1,1,rf,of,mf)
        st[kind]+= o is not None and o[1]==r and o[0][0]==c[0] and o[0][1]==c[1]
    res.append((sum(st.values()),(rf,of,mf,af),dict(st)))
res.sort(reverse=True)
for r_ in res[:8]: print(r_)
