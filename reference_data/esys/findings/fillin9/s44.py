"""X line class a/none: library error vs |beta| = |du/kk| (and Y line: vs |kk/du|)"""
import pickle, collections, math
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
B=collections.defaultdict(list)
for (cl,yc), L in D.items():
    if cl=='ab': continue
    for c, res in L[:3000]:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        kk=(v2+r2)-(v1+r1); du=u2-u1
        if kk==0 or du==0: continue
        b=abs(du/kk)
        ol=res['X',1.0]
        if not ol[0]: continue
        er=abs(ol[2]-R)*2**52; ex=abs(ol[1][0]-X)*2**52
        bin_=min(int(math.log2(b)+6),12) if b>0 else 0
        B[bin_].append((er,ex))
for k in sorted(B):
    v=B[k]; ers=sorted(t[0] for t in v); exs=sorted(t[1] for t in v)
    print('|beta| ~ 2^%d: n %d  r err median %.2f p90 %.1f | x err median %.2f p90 %.1f'%(k-6,len(v),ers[len(v)//2],ers[int(len(v)*.9)],exs[len(v)//2],exs[int(len(v)*.9)]))
