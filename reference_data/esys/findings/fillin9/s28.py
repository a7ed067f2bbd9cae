"""Y line class p/n: is y_lib = fl(Y0 + fl(Y1*x')) for some x' near R (within k ulp)? and near x_lib?"""
import pickle, collections, math
from yc import ycand
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
def sh(v,k):
    for _ in range(abs(k)): v = math.nextafter(v, math.inf if k>0 else -math.inf)
    return v
st=collections.Counter()
for (cl,yc), L in D.items():
    if yc=='pq': continue
    for c, res in L[:1500]:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        cc=ycand((v1,u1),(v2,u2),r1,r2,1.0)
        if cc is None: continue
        I=cc[2]; Y0,Y1=I['Y0'],I['Y1']
        for sg in (1.0,-1.0):
            ol=res['Y',sg]
            if not ol[0]: continue
            yl=ol[1][1]; xl=ol[1][0]
            st[yc+' n']+=1
            for base,lab in ((R,'R'),(xl,'xlib')):
                ks=[k for k in range(-40,41) if Y0+Y1*sh(base,k)==yl]
                mk=min((abs(k) for k in ks), default=None)
                st['%s %s min|k|=%s'%(yc,lab,mk if mk is None or mk<=4 else '>4')]+=1
for k in sorted(st): print(k, st[k])
