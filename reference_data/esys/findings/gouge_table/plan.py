import math, itertools
def cnt(L,c,t0,s):
    n=0
    while L>c*(t0+s*n): n+=1
    return n
def plan(x0,x1,y1,z1,r):
    s3,s83=math.sqrt(3.0),math.sqrt(8.0/3.0)
    lx,ly,lz=x1-x0,y1,z1
    nk=1+cnt(lz/s3,r,1.5,1); nj=1+cnt(ly/s83,r,1.5,1)
    ni=cnt(lx,r,3.25 if nk>1 and nj>1 else -0.75,2)
    xm=(((x0+r)+2.0*r*(ni-1.0))+r)+r+r
    zm=((0+r)+((nk-1.0)+1.0/3.0)*s3*r)+r
    lo=(x0+r)-r
    u=s83*r
    b=lambda n:((0+r)+n*u)+r
    return ni,nj,nk,lo,xm,b(nj-1),zm
if __name__=='__main__':
    for x0,x1,r,want in [(-0.95,9.14,0.797,7.817000000000001),(-1.48,7.95,0.701,7.633),(-2.71,2.77,0.688,2.105999999999999),(0,6,0.6,5.399999999999999)]:
        ni,nj,nk,lo,xm,yt,zm=plan(x0,x1,10,4,r)
        print(ni,nj,nk,repr(lo),repr(xm),repr(yt),repr(zm))
        # brute force: sums of terms
        terms={'x0':x0,'r':r,'2r':2*r}
        c=[]
        # sequences: start x0, add r k1 times, 2r*(ni-1) once, ...
        for seq in itertools.product(['r','2r','big','-r'],repeat=4):
            for start in ['x0','x0+r-r']:
                v = x0 if start=='x0' else (x0+r)-r
                used=False
                for t in seq:
                    if t=='r': v+=r
                    elif t=='2r': v+=2*r
                    elif t=='-r': v-=r
                    else: v+=2*r*(ni-1); used=True
                if used and v==want: c.append((start,seq))
        print(want, c[:8])
