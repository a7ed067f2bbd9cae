import pickle, math
from urhs import fill2
S=pickle.load(open('upe.pkl','rb'))
for w in (2,0):
    for P,rs,o in S[w][:80]:
        c=fill2(P,rs,0)
        if c[0]!=o[2] or c[1]!=tuple(o[1][:2]):
            print(w,'r ulps %+d'%round((o[2]-c[0])/math.ulp(c[0])), 'Mx %+d My %+d'%(round((o[1][0]-c[1][0])/math.ulp(c[1][0])),round((o[1][1]-c[1][1])/math.ulp(c[1][1]))), 'rs %.3f %.3f %.3f r %.3f'%(*rs,o[2]))
