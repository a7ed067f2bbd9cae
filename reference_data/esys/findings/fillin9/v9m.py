"""vector file: c computed as different 4-term sums of |t1|,|t2| (same value 2(|t1|+|t2|), different rounding)"""
import collections, math
import final9
L=[l.split() for l in open('/work/main/reference_data/esys/findings/fillin/fillinwp2d_vectors.txt') if not l.startswith('#')]
forms={'2(a+b)':lambda a,b:2*(a+b),'((a+b)+a)+b':lambda a,b:((a+b)+a)+b,'((a+a)+b)+b':lambda a,b:((a+a)+b)+b,
       '((b+a)+b)+a':lambda a,b:((b+a)+b)+a,'((a+b)+b)+a':lambda a,b:((a+b)+b)+a,'a+(b+(a+b))':lambda a,b:a+(b+(a+b)),
       '(2a+b)+b':lambda a,b:(2*a+b)+b,'(2b+a)+a':lambda a,b:(2*b+a)+a,'((b+b)+a)+a':lambda a,b:((b+b)+a)+a}
st=collections.Counter()
orig=final9.fillinwp2d
import types
for nm,f in forms.items():
    src=open('final9.py').read().replace("c = 2*(abs(t1) + abs(t2))","c = CF(abs(t1), abs(t2))")
    g={'CF':f}; exec(src,g)
    for t in L:
        v=[float.fromhex(x) for x in t[1:]]
        if not int(v[14]): continue
        kind,p1,p2,Q,D,r1,r2,c,r=(t[0],v[0:2],v[3:5],v[6:8],v[9:11],v[12],v[13],v[15:17],v[18])
        o=g['fillinwp2d'](p1,p2,Q,D,r1,r2)
        st[(nm,kind)]+= o is not None and o[1]==r and o[0][0]==c[0] and o[0][1]==c[1]
for k in sorted(st): print(k, st[k])
