import json, sys
exec(open('align.py').read().split("print(len(es),len(rs))")[0])
def streaks(seq):
    out=[]; s=0
    for e in seq:
        if e['res'] is None: s+=1
        else: out.append(s); s=0
    return out, s
lo=es[:697]; hi=es[697:1796]
for name,ph in [('lo',lo),('hi',hi)]:
    st,fin=streaks(ph)
    print(name,'trials',len(ph),'succ',len(st),'fails',len(ph)-len(st),'final',fin)
    print(' streaks',st)
