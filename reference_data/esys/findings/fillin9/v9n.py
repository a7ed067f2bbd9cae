"""vector file: alternative forms of A (the row normal) and e1"""
import collections
L=[l.split() for l in open('/work/main/reference_data/esys/findings/fillin/fillinwp2d_vectors.txt') if not l.startswith('#')]
base=open('final9.py').read()
forms={
 'cur': "    A = [a[0] - e1*n[0], a[1] - e1*n[1]]\n",
 'kk1': "    A = [(P2[0] + r2*n[0]) - (P1[0] + r1*n[0]), (P2[1] + r2*n[1]) - (P1[1] + r1*n[1])]\n",
 'kk2': "    A = [(P2[0] - P1[0]) + (r2 - r1)*n[0], (P2[1] - P1[1]) + (r2 - r1)*n[1]]\n",
 'kk3': "    A = [(P2[0] + r2*n[0]) - (P1[0] + r1*n[0]), (P2[1] + r2*n[1]) - (P1[1] + r1*n[1])]\n" ,
 'kk4': "    A = [(P2[0] - (P1[0] + e1*n[0])), (P2[1] - (P1[1] + e1*n[1]))]\n",
 'kk5': "    A = [(P2[0] + r2*n[0]) - P1[0] - r1*n[0], (P2[1] + r2*n[1]) - P1[1] - r1*n[1]]\n",
 'kk6': "    A = [P2[0] - P1[0] - e1*n[0], P2[1] - P1[1] - e1*n[1]]\n",
 'kk7': "    A = [(P2[0] - e1*n[0]) - P1[0], (P2[1] - e1*n[1]) - P1[1]]\n",
}
st=collections.Counter()
for nm,fl in forms.items():
    src=base.replace("    A = [a[0] - e1*n[0], a[1] - e1*n[1]]\n", fl)
    g={}; exec(src,g)
    for t in L:
        v=[float.fromhex(x) for x in t[1:]]
        if not int(v[14]): continue
        kind,p1,p2,Q,D,r1,r2,c,r=(t[0],v[0:2],v[3:5],v[6:8],v[9:11],v[12],v[13],v[15:17],v[18])
        o=g['fillinwp2d'](p1,p2,Q,D,r1,r2)
        st[(nm,kind)]+= o is not None and o[1]==r and o[0][0]==c[0] and o[0][1]==c[1]
for k in sorted(st): print(k, st[k])
