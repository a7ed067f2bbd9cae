import pickle, math, itertools
from ucand import solve, parts, dot, QC
def M1(q): return (q['N1'][0]/q['D'],q['N1'][1]/q['D'])
def M0(q): return (q['N0'][0]/q['D'],q['N0'][1]/q['D'])
QA={'a0':lambda q:dot(q['N1'],q['N1'])/q['DD']-1.0,
    'a2':lambda q:dot(M1(q),M1(q))-1.0,
    'a3':lambda q:q['N1'][0]*q['N1'][0]/q['DD']+q['N1'][1]*q['N1'][1]/q['DD']-1.0,
    'a6':lambda q:dot(q['N1'],q['N1'])/q['D']/q['D']-1.0}
QB={'b0':lambda q:2.0*dot(q['N0'],q['N1'])/q['DD']-2.0*dot(q['p3'],q['N1'])/q['D']-2.0*q['r3'],
    'b7':lambda q:2.0*dot(q['N0'],q['N1'])/q['DD']-2.0*dot(q['p3'],M1(q))-2.0*q['r3'],
    'b8':lambda q:2.0*dot(M0(q),M1(q))-2.0*dot(q['p3'],M1(q))-2.0*q['r3'],
    'b9':lambda q:2.0*dot(q['N0'],q['N1'])/q['DD']-2.0*(dot(q['p3'],q['N1'])/q['D']+q['r3']),
    'b12':lambda q:2.0*(dot(q['N0'],q['N1'])-q['D']*dot(q['p3'],q['N1']))/q['DD']-2.0*q['r3'],
    'b14':lambda q:2.0*dot(q['N0'],q['N1'])/q['D']/q['D']-2.0*dot(q['p3'],q['N1'])/q['D']-2.0*q['r3'],
    'b15':lambda q:2.0*(dot(q['N0'],q['N1'])/q['D']-dot(q['p3'],q['N1']))/q['D']-2.0*q['r3'],
    'b16':lambda q:(2.0*dot(q['N0'],q['N1'])/q['DD']-2.0*dot(q['p3'],q['N1'])/q['D'])-2.0*q['r3'],
    'b17':lambda q:2.0*dot(q['N0'],q['N1'])/q['DD']-(2.0*dot(q['p3'],q['N1'])/q['D']-(-2.0*q['r3'])),
    'b18':lambda q:2.0*dot(q['N1'],q['N0'])/q['DD']-2.0*dot(q['N1'],q['p3'])/q['D']-2.0*q['r3'],
    'b19':lambda q:-2.0*q['r3']+(2.0*dot(q['N0'],q['N1'])/q['DD']-2.0*dot(q['p3'],q['N1'])/q['D']),
    'b20':lambda q:2.0*(dot(q['N0'],q['N1'])/q['DD'])-(2.0*(dot(q['p3'],q['N1'])/q['D'])+2.0*q['r3'])}
sets=pickle.load(open('ucp.pkl','rb'))
res={}
for T,cs in sets.items():
    for P,rs,o in cs:
        q=parts(P,rs,0)
        for (an,af),(bn,bf) in itertools.product(QA.items(),QB.items()):
            R=solve(af(q),bf(q),QC['c0'](q))
            res.setdefault((an,bn),0); res[(an,bn)]+=R==o[2]
for k,v in sorted(res.items(),key=lambda kv:-kv[1])[:15]: print(k,v,'/600')
