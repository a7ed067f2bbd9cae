import pickle, math
cp=[c for c in pickle.load(open('cp.pkl','rb')) if c[5][0]]
for p1,p2,r1,r2,(X,R),o in cp:
    if o[2]==R and o[1][0]==X: continue
    if abs(o[2]-R)>1e-6: continue
    k1=p1[1]+r1;k2=p2[1]+r2
    print('r %+.1f ulp x %+.1f ulp | p1 %s p2 %s r1 %s r2 %s | X %s R %s kk %s du %s'%((o[2]-R)/math.ulp(R),(o[1][0]-X)/math.ulp(X) if X else o[1][0],p1[:2],p2[:2],r1,r2,X,R,k2-k1,p2[0]-p1[0]))
