import pickle, math, itertools
cases=pickle.load(open('c1.pkl','rb'))
src=open('/work/main/reference_data/esys/findings/fillin3/wp2.py').read()
exec(src[src.index('def cand'):src.index('for nv,sv')])
for nv,sv,refv,gv in itertools.product((0,1),(0,1,2),(0,1),(0,1,2)):
    n=rm=xm=0; errs=[]
    for p1,p2,r1,r2,o in cases:
        try: c=cand(p1,p2,(0.0,0.0),(1.0,0.0),r1,r2,nv,sv,refv,gv)
        except ZeroDivisionError: c=None
        if c is None: continue
        n+=1; rm+=c[0]==o[2]; xm+=c[1][0]==o[1][0]; errs.append(abs(c[0]-o[2])/math.ulp(o[2]))
    errs.sort()
    if n: print(nv,sv,refv,gv,n,rm,xm,errs[n//2],errs[-3:])
