import pickle, math, itertools
sq=math.sqrt
G=[g for g in pickle.load(open('cgar.pkl','rb')) if g[4][0]][:80]
def pre(p1,p2,r1,r2,nv):
    u1,v1,u2,v2=p1[0],p1[1],p2[0],p2[1]
    n1=u1*u1+v1*v1; n2=u2*u2+v2*v2
    if nv==0: N0=0.5*((n2-(r2*r2-r1*r1))-n1); D=(v2-v1)-(r1-r2); N1=-(u2-u1)
    elif nv==1: N0=(n2-r2*r2)-(n1-r1*r1); D=2*((v2+r2)-(v1+r1)); N1=-2*(u2-u1)
    elif nv==2: N0=0.5*((n2-n1)-(r2*r2-r1*r1)); D=(v2+r2)-(v1+r1); N1=u1-u2
    al=N0/D; be=N1/D
    return al,be,u1,v1,r1,n1
def summ(ts,perm):
    s=ts[perm[0]]
    for i in perm[1:]: s=s+ts[i]
    return s
res=[]
P=[ [pre(g[0],g[1],g[2],g[3],nv) for g in G] for nv in range(3)]
for nv in range(3):
  for bsplit in (0,1):
    for csplit in (0,2):
      Bp=list(itertools.permutations(range(4 if bsplit==0 else 5)))
      Cp=list(itertools.permutations(range(4 if csplit==0 else 3)))
      # precompute term values
      TB=[];TC=[]
      for al,be,u,v,rr,nn in P[nv]:
          if bsplit==0: tb=[2.0*al*be,-2.0*u,-2.0*v*be,-2.0*be*(al+rr)]
          else: tb=[2.0*al*be,-2.0*u,-2.0*v*be,-2.0*be*al,-2.0*be*rr]
          if csplit==0: tc=[al*al,nn,-2.0*v*al,-(al+rr)*(al+rr),0.0]
          elif csplit==1: tc=[al*al,u*u,v*v,-2.0*v*al,-al*al,-2.0*rr*al,-rr*rr]
          else: tc=[u*u,(al-v)*(al-v),-(al+rr)*(al+rr),0.0]
          TB.append(tb);TC.append(tc)
      for bp in Bp:
        Bs=[summ(tb,bp) for tb in TB]
        for cp in Cp:
          m=0
          for (al,be,u,v,rr,nn),B,tc,g in zip(P[nv],Bs,TC,G):
              C=summ(tc,cp); A=1.0+be*be-be*be
              d=B*B-4.0*A*C
              if not d>=0 or A==0: continue
              s=sq(d); X=g[4][1][0]
              m+=((-B-s)/(2.0*A)==X) or ((-B+s)/(2.0*A)==X)
          res.append((m,nv,bsplit,csplit,bp,cp))
res.sort(key=lambda t:-t[0]); print(len(G)); [print(r) for r in res[:8]]
