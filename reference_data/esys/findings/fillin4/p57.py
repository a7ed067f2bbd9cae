import pickle, math, itertools
src=open('p16.py').read().split("if __name__")[0]; g16={}; exec(src.replace("cases=pickle.load(open('c1.pkl','rb'))",""),g16)
src=open('p44.py').read().split("if __name__")[0]; g44={}; exec(src,g44)
src=open('p42.py').read().split("if __name__")[0]; g42={}; exec(src,g42)
p1=[0.671875,0.40625,0];p2=[0.15625,0.3125,0];r1=0.34375;r2=0.109375
X=0.296875;R=0.125
import sys
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
o=fillinwp2(p1,p2,[0,0,0],[1,0,0],r1,r2); print('lib',(o[1][0]-X)/math.ulp(X),(o[2]-R)/math.ulp(R))
for V in itertools.product((1,2),(0,1,2),(0,1,2,3)):
    c=g16['cand'](p1,p2,r1,r2,*V); print('p16',V,(c[1]-X)/math.ulp(X),(c[0]-R)/math.ulp(R))
for V in itertools.product(range(4),range(3),range(4),range(2),range(1)):
    c=g44['cand'](p1,p2,r1,r2,V)
    if c: print('p44',V,(c[1][0]-X)/math.ulp(X),(c[0]-R)/math.ulp(R))
