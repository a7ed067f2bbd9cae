import pickle, math, itertools
exec(open('s12.py').read().split('res=[]')[0])
res=[]
for V in itertools.product(range(4),range(2),range(3),range(8),range(8),range(1)):
    m=0
    for p1,p2,r1,r2,a in G:
        if not a[0]: continue
        try: c=cand(p1,p2,r1,r2,V)
        except (ZeroDivisionError,OverflowError): c=None
        if c is None: continue
        m+= c[1]==a[1][0]
    res.append((m,V))
res.sort(reverse=True); print(res[:6])
# distance in ulps of x for best
V=res[0][1]
for p1,p2,r1,r2,a in G[:20]:
    c=cand(p1,p2,r1,r2,V)
    print((c[1]-a[1][0])/math.ulp(a[1][0]) if c else None, end=' ')
