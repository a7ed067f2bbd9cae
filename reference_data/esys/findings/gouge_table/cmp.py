# compare "case packed" particle lines of esys-rs output against ESyS's gouge.txt: leading agreement
import sys
def cases(t):
    out={}; cur=''
    for l in t.splitlines():
        if l.startswith('case '): cur=l.split(':')[0]
        out.setdefault(cur,[]).append(l)
    return out
got=cases(open(sys.argv[1]).read()); want=cases(open(sys.argv[2]).read())
for name in sorted(want):
    g=[l for l in got.get(name,[]) if l.startswith('p ')]; w=[l for l in want[name] if l.startswith('p ')]
    k=0
    while k<min(len(g),len(w)) and g[k]==w[k]: k+=1
    # tolerant agreement
    def num(l): return [float(x) for x in l.split()[1:]]
    t=0; worst=0
    while t<min(len(g),len(w)):
        a,b=num(g[t]),num(w[t])
        d=max(abs(x-y) for x,y in zip(a,b)) if len(a)==len(b) else 1
        if d>1e-6: break
        worst=max(worst,d); t+=1
    print(name, 'exact-leading', k, 'within1e-6', t, 'worst', worst, 'counts', len(g), len(w))
    for l in want[name]:
        if not l.startswith('p '): pass
