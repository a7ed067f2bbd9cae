"""Y line class p: for D+ and D-, which single-intermediate shift (Y1, qa, qb, d) by k ulp reproduces lib x"""
import pickle, collections, math
from yc import ycand
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
def sh(v,k):
    for _ in range(abs(k)): v = math.nextafter(v, math.inf if k>0 else -math.inf)
    return v
def solve(qa,qb,qc,d=None):
    if d is None: d = qb*qb - 4*qa*qc
    if d<0: return None
    s = math.sqrt(d); xs = [(-qb - s)/(2*qa), (-qb + s)/(2*qa)]
    xs = [x for x in xs if x>0]
    return min(xs) if xs else None
st = collections.Counter(); n=0
for (cl,yc), L in D.items():
    if yc!='p': continue
    for c, res in L:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        a, b = res['Y',1.0], res['Y',-1.0]
        if not (a[0] and b[0]): continue
        cc = ycand((v1,u1),(v2,u2),r1,r2,1.0)
        I = cc[2]
        out = {}
        for lab, ol in (('+',a),('-',b)):
            xl = ol[1][0]
            ks = {}
            for k in range(-4,5):
                for nm in ('qa','qb','d'):
                    J = dict(I); J[nm] = sh(I[nm],k)
                    x = solve(J['qa'],J['qb'],I['qc'], J['d'] if nm=='d' else None)
                    if x == xl: ks.setdefault(nm,[]).append(k)
            out[lab] = ks
        st['n']+=1
        st['same x']+= a[1][0]==b[1][0]
        key = ' '.join('%s:%s'%(l, ','.join('%s%s'%(nm,v) for nm,v in sorted(out[l].items()))) for l in '+-')
        if n<40: print(a[1][0]==b[1][0], key, 'qa %.3g Y1 %.3g qb %.3g qc %.3g'%(I['qa'],I['Y1'],I['qb'],I['qc'])); n+=1
print(st)
