# align ESyS trials (tr2 trace) with esys-rs's GT_DEBUG trial lines: first trial with a different outcome
import json, sys
L=[json.loads(l) for l in open(sys.argv[1])]
es=[]; cur=None
for o in L:
    if o['ev']=='unv' and o['rad']==0.001 and (cur is None or o['P']!=cur['P']):
        cur={'P':o['P'],'res':None,'q':[]}; es.append(cur)
    if o['ev']=='unv': cur['q'].append((o['rad'],len(o['res'])))
    if o['ev']=='fit' and 'r' not in cur: cur['r']=o['cand']['r']
    if o['ev']=='fitret' and o['res']['r']!=0.0 and cur['res'] is None:
        cur['res']=o['res']['p']+[o['res']['r']]
rs=[]
for l in open(sys.argv[2]):
    if not l.startswith('TRIAL'): continue
    a=l.split(' -> '); v=a[0].split()[1:]
    P=[float(x) for x in v[:3]]; r=float(v[3])
    res=None if a[1].strip()=='None' else [float(x) for x in a[1].strip().strip('Some(())').split(',')]
    rs.append({'P':P,'r':r,'res':res})
print(len(es),len(rs))
for i,(e,r) in enumerate(zip(es,rs)):
    samep=max(abs(x-y) for x,y in zip(e['P'],r['P']))<1e-9
    sameres=(e['res'] is None)==(r['res'] is None) and (e['res'] is None or max(abs(x-y) for x,y in zip(e['res'],r['res']))<1e-6)
    if not samep or not sameres:
        print('first difference at trial',i); print(' ESyS',e); print(' rs  ',r); break
# runs of fails in ESyS: trial index of each success, and the streak before each phase change (y jump)
succ=[i for i,e in enumerate(es) if e['res'] is not None]
print('ESyS successes near 697:', [i for i in succ if 600<i<760])
succ_rs=[i for i,e in enumerate(rs) if e['res'] is not None]
print('rs successes near 697:', [i for i in succ_rs if 600<i<760])
# max streak in ESyS within blk_lo
streak=0; mx=0
for i,e in enumerate(es[:697]):
    streak = 0 if e['res'] is not None else streak+1; mx=max(mx,streak)
print('ESyS max streak before 697', mx, 'final streak', streak)
