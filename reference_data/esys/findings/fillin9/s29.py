"""X line 'ab' cases where D = -e_x is not exact, and joint-invariance failures"""
import sys, pickle, collections, math; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
for (cl,yc), L in D.items():
    if cl!='ab': continue
    for c,res in L:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        for sg in (1.0,-1.0):
            ol=res['X',sg]
            if not ol[0] or not (ol[2]==R and ol[1][0]==X):
                m=fillinwp2([-u1,v1,0],[-u2,v2,0],[0,0,0],[-sg,0,0],r1,r2)
                print('sg',sg,'case',c[:8],'lib',ol,'mirror+flip',m)
