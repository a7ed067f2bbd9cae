"""Y line: transplant computed relative to O = Q + c*Dhat (c = a configuration length); score x and y"""
import pickle, collections, math
from yc import ycand
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
st=collections.Counter()
for (cl,yc), L in D.items():
    if yc=='pq': continue
    for c, res in L[:1200]:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        for sg in (1.0,-1.0):
            ol=res['Y',sg]
            if not ol[0]: continue
            cs={'0':0.0,'v1':v1,'v2':v2,'r1':r1,'r2':r2,'k1':v1+r1,'k2':v2+r2,'|P1|':math.sqrt(v1*v1+u1*u1),'|P2|':math.sqrt(v2*v2+u2*u2),
                'u1':u1,'u2':u2,'1':1.0}
            for nm,cv in cs.items():
                for mult,lab in ((sg,'+sg'),(-sg,'-sg')):
                    oy = mult*cv
                    P1=(v1,u1-oy); P2=(v2,u2-oy)
                    cc=ycand(P1,P2,r1,r2,1.0)
                    if cc is None: continue
                    x,y=cc[0],cc[1]
                    k='%s %s*%s'%(yc,lab,nm)
                    st[k+' x']+= x==ol[1][0]; st[k+' y']+= (oy+y)==ol[1][1]
            st[yc+' n']+=1
for k,v in sorted(st.items(), key=lambda t:-t[1])[:40]: print(k, v)
