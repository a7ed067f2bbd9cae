import pickle, sys
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
out=pickle.load(open('c0.pkl','rb'))
for p1,p2,r1,r2,eps,o,o2 in out[:4]:
    base=fillinwp2(p1,p2,[0,0,0],[1,0,0],r1,r2)
    line=[]
    for e in (1e-9,4e-9,4.9e-9,4.99e-9,5.01e-9,5.1e-9,6e-9,2e-8):
        # change kk by e via p2.y (keeps r2)
        a=fillinwp2(p1,[p2[0],p2[1]+e,0],[0,0,0],[1,0,0],r1,r2)
        line.append('%.1e:%s%.2e'%(e,'ok' if a[0] else 'F',(a[2]-base[2])/e))
    print(' '.join(line))
