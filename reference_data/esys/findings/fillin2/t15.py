exec(open('t12.py').read().split('print(pts)')[0])
from c3diag import coord, n2
def cand(ps,mode):
    p1=ps[0]; E=[]
    for pj in ps[1:]:
        d=[pj[i]-p1[i] for i in range(3)]; E.append((d,0.5*(n2(pj)-n2(p1))))
    return [coord(E,k,None) for k in range(3)]
for e in range(1040,1068,2):
    q=[list(p) for p in pts]; q[2][0]=2.0**-e
    o=fillin3(*q,rr,rr,rr,rr)
    try: x=cand(q,0)
    except ZeroDivisionError: x=[None]*3
    print(e,o[1][2],x[2])
