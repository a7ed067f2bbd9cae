exec(open('t12.py').read().split('print(pts)')[0])
from c3diag import coord, n2
def cand(ps,sa,sb):
    p1=ps[0]; E=[]
    for pj in ps[1:]:
        d=[sa*(pj[i]-p1[i]) for i in range(3)]; E.append((d,sb*(n2(pj)-n2(p1))))
    return [coord(E,k,None) for k in range(3)]
for sa,sb in ((1,0.5),(2,1),(-2,-1),(-1,-0.5),(4,2)):
    good=0; tot=0
    for e in range(1040,1068):
        q=[list(p) for p in pts]; q[2][0]=2.0**-e
        o=fillin3(*q,rr,rr,rr,rr)
        try: x=cand(q,sa,sb)
        except ZeroDivisionError: x=[None]*3
        tot+=1; good+=o[1][2]==x[2]
    print(sa,sb,good,tot)
