exec(open('t12.py').read().split('print(pts)')[0])
import numpy as np, itertools
a2,a3,a4=[np.array(p) for p in pts[1:]]; a3[0]=0.0
det=np.linalg.det(np.array([a2,a3,a4]))
print('det',det)
vals={'a2x':a2[0],'a2y':a2[1],'a2z':a2[2],'a3y':a3[1],'a3z':a3[2],'a4x':a4[0],'a4y':a4[1],'a4z':a4[2],'det':det}
names=list(vals)
K=0.016515225172042847; Kn=0.005509622395038605
for n in (1,2,3,4):
    for comb in itertools.combinations_with_replacement(names,n):
        v=np.prod([vals[c] for c in comb])
        if abs(abs(v)/K-1)<0.01: print('K',comb,v/K)
        if abs(abs(v)/Kn-1)<0.01: print('Kn',comb,v/Kn)
# minors
m = {}
for (i,j) in ((0,1),(1,2),(0,2)):
    m['m24_%d%d'%(i,j)]=a2[i]*a4[j]-a2[j]*a4[i]
print(m)
print(2*a2[0]*a4[0]*det/K, 2*a2[0]*a4[0]*det)
# numerator candidate: z numerator of Cramer (rhs halves) times same factor
b=np.array([0.5*np.dot(a2,a2),0.5*np.dot(a3,a3),0.5*np.dot(a4,a4)])  # p1=0, equal radii
Mz=np.array([a2,a3,a4]); Mz[:,2]=b
print(2*a2[0]*a4[0]*np.linalg.det(Mz)/Kn)
