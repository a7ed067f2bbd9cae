import pickle, math
out=pickle.load(open('c0.pkl','rb'))
sq=math.sqrt
cnt={}
def add(k,v): cnt[k]=cnt.get(k,0)+bool(v)
for p1,p2,r1,r2,eps,o,o2 in out:
    u1,v1,u2,v2=p1[0],p1[1],p2[0],p2[1]; X=o[1][0]; R=o[2]
    for i,(u,v,rr) in enumerate(((u1,v1,r1),(u2,v2,r2))):
        W=[(R+rr)**2-(R-v)**2, 2*R*(v+rr)-(v*v-rr*rr), (R+rr-(R-v))*(R+rr+(R-v)), (R+rr)*(R+rr)-(R-v)*(R-v)]
        for j,w in enumerate(W):
            if w<0: continue
            add('p%d%d'%(i,j), X==u+sq(w) or X==u-sq(w))
print(len(out),cnt)
