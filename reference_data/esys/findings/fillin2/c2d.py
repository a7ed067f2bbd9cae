import pickle, itertools
cases=pickle.load(open('eq2.pkl','rb'))
def rhs(pj,pP,form):
    if form=='R1': return 0.5*((pj[0]*pj[0]+pj[1]*pj[1])-(pP[0]*pP[0]+pP[1]*pP[1]))
    if form=='R2': return 0.5*((pj[0]*pj[0]-pP[0]*pP[0])+(pj[1]*pj[1]-pP[1]*pP[1]))
    if form=='R3': return 0.5*((pj[0]-pP[0])*(pj[0]+pP[0])+(pj[1]-pP[1])*(pj[1]+pP[1]))
    if form=='R4':
        d=(pj[0]-pP[0],pj[1]-pP[1]); return 0.5*(d[0]*d[0]+d[1]*d[1])
def solve(a,b,c,d,e,f,s):
    if s=='S1':
        det=a*d-b*c; return (e*d-b*f)/det,(a*f-e*c)/det
    if s=='S2':
        inv=1.0/(a*d-b*c); return (e*d-b*f)*inv,(a*f-e*c)*inv
    if s=='S3':
        m=c/a; d2=d-m*b; f2=f-m*e; y=f2/d2; return (e-b*y)/a,y
    if s=='S3y':  # eliminate y first using row1
        m=d/b; c2=c-m*a; f2=f-m*e; x=f2/c2; return x,(e-a*x)/b
    if s=='S1b':
        det=a*d-b*c; x=(e*d-b*f)/det; y=(f-c*x)/d; return x,y
    if s=='S1c':
        det=a*d-b*c; x=(e*d-b*f)/det; y=(e-a*x)/b; return x,y
    if s=='S1d':
        det=a*d-b*c; y=(a*f-e*c)/det; x=(e-b*y)/a; return x,y
    if s=='S1e':
        det=a*d-b*c; y=(a*f-e*c)/det; x=(f-d*y)/c; return x,y
res={}
for P in range(3):
    others=[j for j in range(3) if j!=P]
    for order in (others, others[::-1]):
        for form in ('R1','R2','R3','R4'):
            for s in ('S1','S2','S3','S3y','S1b','S1c','S1d','S1e'):
                m=[0,0,0]
                for ps,r,o in cases:
                    pP=ps[P]; pj,pk=ps[order[0]],ps[order[1]]
                    a,b=pj[0]-pP[0],pj[1]-pP[1]; c,d=pk[0]-pP[0],pk[1]-pP[1]
                    e,f=rhs(pj,pP,form),rhs(pk,pP,form)
                    try: x,y=solve(a,b,c,d,e,f,s)
                    except ZeroDivisionError: continue
                    if form=='R4': x,y=x+pP[0],y+pP[1]
                    m[0]+=x==o[1][0]; m[1]+=y==o[1][1]; m[2]+=(x==o[1][0] and y==o[1][1])
                res[(P,tuple(order),form,s)]=m
for k,v in sorted(res.items(),key=lambda kv:-kv[1][2])[:15]: print(k,v)
