import pickle, math, itertools
L=pickle.load(open('cdu0.pkl','rb'))
sq=math.sqrt
cnt={}
def add(k,v): cnt[k]=cnt.get(k,0)+bool(v)
for p1,p2,r1,r2,o in L:
    u,v1,v2=p1[0],p1[1],p2[1]; X=o[1][0]; R=o[2]
    for i,(va,ra,vb,rb) in enumerate(((v1,r1,v2,r2),(v2,r2,v1,r1))):
        Ra=R+ra; Rb=R+rb; dv=vb-va; d=sq(dv*dv); d2=dv*dv
        a=(Ra*Ra-Rb*Rb+d2)/(2*d); h=sq(max(0,Ra*Ra-a*a))
        add('ci%d'%i,X==u-h)
        a2=(Ra*Ra-Rb*Rb+d*d)/(2*d); h2=sq(max(0,Ra*Ra-a2*a2)); add('cj%d'%i,X==u-h2)
        # via y offset from centre: (R - va)
        h3=sq(max(0,Ra*Ra-(R-va)**2)); add('ck%d'%i,X==u-h3)
        h4=sq(max(0,(Ra-(R-va))*(Ra+(R-va)))); add('cl%d'%i,X==u-h4)
        h5=sq(max(0,(Ra-(va-R))*(Ra+(va-R)))); add('cm%d'%i,X==u-h5)
        h6=sq(max(0,Ra*Ra-(va-R)*(va-R))); add('cn%d'%i,X==u-h6)
        h7=sq(max(0,(Ra+R-va)*(Ra-R+va))); add('co%d'%i,X==u-h7)
print(cnt)
