"""X line du=0 u!=0: disc-1 transplant computed relative to O = Q + c*sigma*e_x, for D = +-e_x"""
import sys, pickle, math, collections; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
cases = pickle.load(open('/tmp/f7/du0u.pkl','rb'))
st=collections.Counter()
def T1(u1,v1,u2,v2,r1,r2):
    n1=u1*u1+v1*v1; n2=u2*u2+v2*v2
    e0=0.5*(((n2-n1)-r2*r2)+r1*r1); kk=(v2-v1)-(r1-r2); du=u2-u1
    Y0=e0/kk; Y1=-du/kk; S=Y0+r1; W=(-u1,Y0-v1)
    qa=(1.0+Y1*Y1)-Y1*Y1; qb=2*(W[0]+W[1]*Y1)-2*S*Y1; qc=(Y0*Y0+(n1-2*(v1*Y0)))-S*S
    d=qb*qb-4*qa*qc
    if d<0: return None
    s=math.sqrt(d); xs=[(-qb-s)/(2*qa),(-qb+s)/(2*qa)]
    best=None
    for x in xs:
        r=Y0+Y1*x
        if r>0 and (best is None or r<best[1]): best=(x,r)
    return best
if __name__=="__main__":
  for cs in cases[:200]:
      u1, v1, u2, v2, r1, r2, o, o0 = cs
      libs={sg: fillinwp2([u1,v1,0],[u2,v2,0],[0,0,0],[sg,0,0],r1,r2) for sg in (1.0,-1.0)}
      cs_={'0':0.0,'v1':v1,'v2':v2,'r1':r1,'r2':r2,'k1':v1+r1,'k2':v2+r2,'1':1.0,'2':2.0,'S':None}
      for nm,c in cs_.items():
          if c is None: continue
          for sg in (1.0,-1.0):
              for m in (1,-1):
                  O=m*sg*c
                  b=T1(u1-O,v1,u2-O,v2,r1,r2)
                  if b is None: continue
                  x=O+b[0]
                  st['%s m%+d'%(nm,m)]+= x==libs[sg][1][0]
  for k,v in sorted(st.items(), key=lambda t:-t[1])[:12]: print(k,v,'/400')
