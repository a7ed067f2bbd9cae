import pickle, math, itertools
exec(open('s7.py').read().split('res=[]')[0].replace("cs=pickle.load(open('cbig.pkl','rb'))",""))
L=pickle.load(open('cdu0.pkl','rb'))
res=[]
for V in itertools.product(range(3),range(2),range(4),range(5),range(6),range(1)):
    m=0
    for p1,p2,r1,r2,o in L:
        try: c=cand(p1,p2,r1,r2,V)
        except ZeroDivisionError: c=None
        if c is None: continue
        m+=c[1]==o[1][0]
    res.append((m,V))
res.sort(reverse=True); print(res[:10])
