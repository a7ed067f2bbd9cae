import pickle, math, itertools
cp=[c for c in pickle.load(open('cp.pkl','rb')) if c[5][0]]
cases=[(c[0],c[1],c[2],c[3],c[5]) for c in cp]
exact=[(c[5][2]==c[4][1]) for c in cp]
print(len(cases),sum(exact))
import importlib.util
def load(fn,name):
    src=open(fn).read().split("if __name__")[0]
    g={}; exec(src,g); return g
g9=load('p9.py','');
src=open('p9.py').read().split('for ref,v')[0].replace("cases=pickle.load(open('c1.pkl','rb'))",""); g9={}; exec(src,g9)
src=open('p21.py').read().split('for qv,rv')[0].replace("cases=pickle.load(open('c1.pkl','rb'))",""); g21={}; exec(src,g21)
g42=load('p42.py',''); g44=load('p44.py','')
def test(name,f):
    m=0; ex=0
    for (p1,p2,r1,r2,o),e in zip(cases,exact):
        try: c=f(p1,p2,r1,r2)
        except ZeroDivisionError: c=None
        if c is None: continue
        m+=c[0]==o[2]
    return m
print('p9',[test('',lambda *a:g9['cand'](*a,ref,v)) for ref in (1,2) for v in (0,1)])
print('p21',[test('',lambda *a:g21['cand'](*a,qv,rv)) for qv in range(3) for rv in range(4)])
best=[]
for V in itertools.product(range(11),(0,),range(4),range(4)):
    best.append((test('',lambda *a:g42['cand'](*a,*V)),V))
print('p42',sorted(best)[-3:])
best=[]
for V in itertools.product(range(4),range(3),range(4),range(2),range(2)):
    best.append((test('',lambda *a:g44['cand'](*a,V)),V))
print('p44',sorted(best)[-3:])
