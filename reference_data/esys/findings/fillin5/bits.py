# best candidate (best.py form) vs fillin2 scheme on dyadic inputs of 8..12 bits
from common import *
def lin(ps,k,expN):
    p1=ps[0]
    a2,a3,a4=[[pj[i]-p1[i] for i in range(3)]+[0.5*(n2(pj)-n2(p1))] for pj in ps[1:]]
    u=(k+1)%3; w=(k+2)%3
    c2,c3,c4=a2[u],a3[u],a4[u]
    R2=[x*(c3*c4) for x in a2]; R3=[x*(c2*c4) for x in a3]; R4=[x*(c2*c3) for x in a4]
    E3w=R3[w]-R2[w]; E4w=R4[w]-R2[w]; E3k=R3[k]-R2[k]; E4k=R4[k]-R2[k]
    D=E3k*E4w-E4k*E3w
    if expN: N=R3[3]*E4w-R2[3]*E4w-R4[3]*E3w+R2[3]*E3w
    else: N=(R3[3]-R2[3])*E4w-(R4[3]-R2[3])*E3w
    return N/D
if __name__=="__main__":
    for bits in (8,10,12,None):
        C=gen(200,100+(bits or 0),bits=bits)
        for expN in (0,1):
            m=[0,0,0,0]
            for ps,rs,o in C:
                e=[lin(ps,k,expN)==o[1][k] for k in range(3)]
                for k in range(3): m[k]+=e[k]
                m[3]+=all(e)
            print(bits,'expanded N' if expN else 'fillin2',m,'of',len(C))
