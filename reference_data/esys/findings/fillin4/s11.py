import pickle, math, itertools
G=pickle.load(open('cgar.pkl','rb'))
exec(open('s7.py').read().split('res=[]')[0].replace("cs=pickle.load(open('cbig.pkl','rb'))",""))
c7=cand
exec(open('s1.py').read().split('res=[]')[0].replace("c1=pickle.load(open('c1.pkl','rb'))","c1=[]").replace("c256=pickle.load(open('c256.pkl','rb'))","c256=[]"))
c1f=cand
src=open('p21.py').read().split('for qv,rv')[0].replace("cases=pickle.load(open('c1.pkl','rb'))",""); g21={}; exec(src,g21)
for p1,p2,r1,r2,a in G[:15]:
    outs=[]
    for f,V in ((c1f,(1,1,0,0,0,0)),(c1f,(1,0,0,0,0,0)),(c7,(1,0,1,0,0,0)),(c7,(1,1,1,0,0,0)),(c7,(1,1,0,1,1,0))):
        try: c=f(p1,p2,r1,r2,V)
        except Exception: c=None
        outs.append('%.4f'%c[0] if c else 'None')
    for V in ((0,0),(1,0),(2,0)):
        try: c=g21['cand'](p1,p2,r1,r2,*V)
        except Exception: c=None
        outs.append('%.4f'%c[0] if c else 'None')
    print('lib %s %.4f | '%(a[0],a[2])+' '.join(outs))
