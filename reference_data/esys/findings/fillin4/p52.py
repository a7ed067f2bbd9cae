import pickle
cases=pickle.load(open('c1.pkl','rb'))
from collections import Counter
c=Counter()
for p1,p2,r1,r2,o in cases:
    x=o[1][0]
    c[(x<p1[0], x<p2[0], p1[0]<p2[0])]+=1
print(c)
