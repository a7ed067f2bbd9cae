import pickle, itertools
STAGE=[0]
cases=pickle.load(open('eq3.pkl','rb'))
def n2(p): return p[0]*p[0]+p[1]*p[1]+p[2]*p[2]
def coord(a,b,k,V):
    """solve for coordinate k: first eliminate axis e1=(k+1)%3 by common multiple, then e2=(k+2)%3."""
    pm,rhsv=V
    e1=(k+1)%3; e2=(k+2)%3
    A2,A3,A4=a; b2,b3,b4=b
    c2,c3,c4=A2[e1],A3[e1],A4[e1]
    if pm==0:   # (eq*u)*v
        m2=lambda q:(q*c3)*c4; m3=lambda q:(q*c2)*c4; m4=lambda q:(q*c2)*c3
    elif pm==1: # eq*(u*v)
        p2=c3*c4; p3=c2*c4; p4=c2*c3
        m2=lambda q:q*p2; m3=lambda q:q*p3; m4=lambda q:q*p4
    elif pm==2: # (eq*v)*u
        m2=lambda q:(q*c4)*c3; m3=lambda q:(q*c4)*c2; m4=lambda q:(q*c3)*c2
    elif pm==3:
        P=(c2*c3)*c4
        m2=lambda q:q*(P/c2); m3=lambda q:q*(P/c3); m4=lambda q:q*(P/c4)
    elif pm==4:
        P=(c2*c3)*c4
        m2=lambda q:(q*P)/c2; m3=lambda q:(q*P)/c3; m4=lambda q:(q*P)/c4
    elif pm==5:
        P=c2*(c3*c4)
        m2=lambda q:q*(P/c2); m3=lambda q:q*(P/c3); m4=lambda q:q*(P/c4)
    elif pm==6:
        P=(c2*c4)*c3
        m2=lambda q:q*(P/c2); m3=lambda q:q*(P/c3); m4=lambda q:q*(P/c4)
    rows=[]
    for (Aj,bj,mj) in ((A3,b3,m3),(A4,b4,m4)):
        rows.append([mj(Aj[e2])-m2(A2[e2]), mj(Aj[k])-m2(A2[k]), mj(bj)-m2(b2)])
    E3,E4=rows
    st=STAGE[0]
    if st==0:
        D=E3[1]*E4[0]-E4[1]*E3[0]; N=E3[2]*E4[0]-E4[2]*E3[0]; return N/D
    if st==1:
        t=E3[0]/E4[0]; return (E3[2]-t*E4[2])/(E3[1]-t*E4[1])
    if st==2:
        t=E4[0]/E3[0]; return (E4[2]-t*E3[2])/(E4[1]-t*E3[1])
    if st==3:
        return (E3[2]/E3[0]-E4[2]/E4[0])/(E3[1]/E3[0]-E4[1]/E4[0])
    if st==4:
        D=E3[1]*E4[0]-E4[1]*E3[0]; N=E3[2]*E4[0]-E4[2]*E3[0]; return N*(1.0/D)
    if st==5:
        return (E3[2]*E4[0]-E4[2]*E3[0])/(E3[1]*E4[0]-E4[1]*E3[0])
def solve(ps,V):
    pm,rhsv=V
    p1=ps[0]
    a=[[pj[i]-p1[i] for i in range(3)] for pj in ps[1:]]
    if rhsv==0: b=[0.5*(n2(pj)-n2(p1)) for pj in ps[1:]]
    elif rhsv==1: b=[0.5*((pj[0]*pj[0]-p1[0]*p1[0])+(pj[1]*pj[1]-p1[1]*p1[1])+(pj[2]*pj[2]-p1[2]*p1[2])) for pj in ps[1:]]
    elif rhsv==2: b=[0.5*((pj[0]-p1[0])*(pj[0]+p1[0])+(pj[1]-p1[1])*(pj[1]+p1[1])+(pj[2]-p1[2])*(pj[2]+p1[2])) for pj in ps[1:]]
    return [coord(a,b,k,V) for k in range(3)]
for V in itertools.product(range(7),range(1)):
  for st in range(5):
    STAGE[0]=st
    m=[0,0,0,0]
    for ps,r,o in cases:
        try: x=solve(ps,V)
        except ZeroDivisionError: continue
        e=[x[k]==o[1][k] for k in range(3)]
        for k in range(3): m[k]+=e[k]
        m[3]+=all(e)
    print(V,st,m)
