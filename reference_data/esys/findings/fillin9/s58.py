"""X line: per case the set of c (O = -sigma*c) that reproduces lib x and r for both D (disc 1); test candidate c formulas"""
import pickle, math, collections
from s57 import T
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
grid=[k/64 for k in range(0,64*12+1)]
rows=[]
for (cl,yc), L in D.items():
    if cl=='ab': continue
    for c, res in L[:60]:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        if not (res['X',1.0][0] and res['X',-1.0][0]): continue
        good=[]
        for cv in grid:
            ok=True
            for sg in (1.0,-1.0):
                ol=res['X',sg]; O=-sg*cv; t=T(u1-O,v1,u2-O,v2,r1,r2,1)
                if t is None or O+t[0]!=ol[1][0] or t[1]!=ol[2]: ok=False; break
            good.append(ok)
        rows.append((c,good))
import pickle as pk; pk.dump(rows, open('/tmp/f9/cint.pkl','wb'))
def member(cv, good):
    i=round(cv*64)
    return 0<=i<len(good) and good[i]
cands={
 '2(|u1|+|u2|)':lambda u1,v1,u2,v2,r1,r2,X,R: 2*(abs(u1)+abs(u2)),
 '|P1|+|P2|':lambda u1,v1,u2,v2,r1,r2,X,R: math.hypot(u1,v1)+math.hypot(u2,v2),
 '2(|P1|+|P2|)':lambda u1,v1,u2,v2,r1,r2,X,R: 2*(math.hypot(u1,v1)+math.hypot(u2,v2)),
 '2(|u1|+|u2|)+|X|':lambda u1,v1,u2,v2,r1,r2,X,R: 2*(abs(u1)+abs(u2))+abs(X),
 '2|u1|+2|u2|+2|X|':lambda u1,v1,u2,v2,r1,r2,X,R: 2*(abs(u1)+abs(u2)+abs(X)),
 '4|u1|':lambda u1,v1,u2,v2,r1,r2,X,R: 4*abs(u1),
 '3(|u1|+|u2|)':lambda u1,v1,u2,v2,r1,r2,X,R: 3*(abs(u1)+abs(u2)),
}
st=collections.Counter(); anyc=0
for c,good in rows:
    if any(good): anyc+=1
    for nm,f in cands.items(): st[nm]+= member(f(*c[:8]),good)
print('cases',len(rows),'with any c',anyc)
for k,v in st.items(): print(k,v)
