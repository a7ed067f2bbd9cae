import pickle, math, mpmath
mpmath.mp.dps=50
cases=pickle.load(open('eq2.pkl','rb'))
for ps,r,o in cases[:30]:
    M=[mpmath.mpf(o[1][0]),mpmath.mpf(o[1][1])]
    ds=[mpmath.sqrt((M[0]-p[0])**2+(M[1]-p[1])**2)-r for p in ps]
    u=math.ulp(o[2])
    print(' '.join('%8.2f'%float((o[2]-d)/u) for d in ds), '  spread %.2f'%float((max(ds)-min(ds))/u))
