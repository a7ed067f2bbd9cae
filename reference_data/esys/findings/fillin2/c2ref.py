import pickle, itertools, math
from c2q import lin, quads, solve, S
from vec import load
G=[]
for kind,inp,ok,out in load('fillin2d'):
    if ok: G.append((inp[0:2],inp[3:5],inp[6:8],inp[9:12],(1,(out[0],out[1],0.0),out[3])))
S['G']=G
def run(T,rh,ref):
    cnt={}
    for p1,p2,p3,rs,o in T:
        P=[p1,p2,p3]
        A,B,n=lin(p1,p2,p3,rs,rh)
        QA,QB,QC=quads(A,B,P[ref],rs[ref],n[ref])
        for kb,qb in QB.items():
            for kc,qc in QC.items():
                R=solve(QA['a0'],qb,qc)
                if R is None: continue
                M=[A[0]+B[0]*R,A[1]+B[1]*R]
                k=(kb,kc); c=cnt.setdefault(k,[0,0]); c[0]+=R==o[2]; c[1]+=(R==o[2] and M[0]==o[1][0] and M[1]==o[1][1])
    return cnt
for mode in ('r1','r2','r3','G'):
    for rh in (0,4):
        for ref in range(3):
            c=run(S[mode],rh,ref)
            best=sorted(c.items(),key=lambda kv:-kv[1][1])[:2]
            print(mode,rh,ref,best,len(S[mode]))
