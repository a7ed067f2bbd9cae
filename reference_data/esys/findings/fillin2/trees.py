import itertools
def trees(S):
    S=tuple(S)
    if len(S)==1: return [S[0]]
    out=[]; first=S[0]; rest=S[1:]
    for k in range(0,len(rest)):
        for comb in itertools.combinations(rest,k):
            S1=(first,)+comb; S2=tuple(x for x in rest if x not in comb)
            if not S2: continue
            for t1 in trees(S1):
                for t2 in trees(S2):
                    out.append((t1,t2))
    return out
def evalall(S, vals, memo=None):
    """list of float values of all trees over S (same order as trees(S))."""
    if memo is None: memo={}
    S=tuple(S)
    if S in memo: return memo[S]
    if len(S)==1: r=[vals[S[0]]]
    else:
        r=[]; first=S[0]; rest=S[1:]
        for k in range(0,len(rest)):
            for comb in itertools.combinations(rest,k):
                S1=(first,)+comb; S2=tuple(x for x in rest if x not in comb)
                if not S2: continue
                v1=evalall(S1,vals,memo); v2=evalall(S2,vals,memo)
                r.extend([a+b for a in v1 for b in v2])
    memo[S]=r; return r
def show(t,names):
    if not isinstance(t,tuple): return names[t]
    return '('+show(t[0],names)+' + '+show(t[1],names)+')'
