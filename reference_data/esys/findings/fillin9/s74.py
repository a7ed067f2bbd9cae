"""exact-answer sets: cases with e0 (shifted frame) == 0 -> library decision"""
import pickle, collections, math
D=pickle.load(open('/tmp/f9/yex.pkl','rb'))
def n2(p): return p[0]*p[0]+p[1]*p[1]
st=collections.Counter()
for (cl,yc),Lc in D.items():
    for cse,res in Lc:
        u1,v1,u2,v2,r1,r2,X,R,o=cse
        for ln in 'XY':
            for sg in (1.0,-1.0):
                ol=res[ln,sg]
                if ln=='X': p1=[u1,v1];p2=[u2,v2];Dv=[sg,0.0]
                else: p1=[v1,u1];p2=[v2,u2];Dv=[0.0,sg]
                t1=p1[0]*Dv[0]+p1[1]*Dv[1]; t2=p2[0]*Dv[0]+p2[1]*Dv[1]; c=2*(abs(t1)+abs(t2))
                O=[-c*Dv[0],-c*Dv[1]]
                P1=[p1[0]-O[0],p1[1]-O[1]]; P2=[p2[0]-O[0],p2[1]-O[1]]
                e0=0.5*(((n2(P2)-n2(P1))-r2*r2)+r1*r1)
                if e0==0: st['e0==0 lib ok=%s'%ol[0]]+=1
print(st)
