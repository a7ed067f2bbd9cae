"""vector A: final9 misses -- features"""
import collections, math
import final9
L=[l.split() for l in open('/work/main/reference_data/esys/findings/fillin/fillinwp2d_vectors.txt') if not l.startswith('#')]
st=collections.Counter(); n=0
for t in L:
    v=[float.fromhex(x) for x in t[1:]]
    if not int(v[14]) or t[0]!='A': continue
    p1,p2,Q,D,r1,r2,c,r=(v[0:2],v[3:5],v[6:8],v[9:11],v[12],v[13],v[15:17],v[18])
    o=final9.fillinwp2d(p1,p2,Q,D,r1,r2)
    okk=o is not None and o[1]==r and o[0][0]==c[0] and o[0][1]==c[1]
    ax=0 if D[0] else 1
    t1=p1[ax]-Q[ax]; t2=p2[ax]-Q[ax]
    k='Q%s D%s samesign%s'%(int(Q[0]),ax,(t1>0)==(t2>0))
    st[k+' n']+=1; st[k+' ok']+=okk
    if not okk and n<12:
        print('Q',Q,'D',D,'t1 %.3f t2 %.3f'%(t1,t2),'r err ulp', (o[1]-r)/math.ulp(r) if o else None, 'along err', (o[0][ax]-c[ax])/math.ulp(c[ax]) if o else None, 'normal err',(o[0][1-ax]-c[1-ax])/math.ulp(c[1-ax]) if o else None); n+=1
for k in sorted(st): print(k, st[k])
