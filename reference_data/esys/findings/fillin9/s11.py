import pickle, collections
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
st=collections.Counter()
for (cl,yc), L in D.items():
    for c,res in L:
        R=c[7]; X=c[6]
        for sg in (1.0,-1.0):
            o=res['Y',sg]
            if not o[0]: continue
            k='%s/%s Y%+d'%(cl,yc,sg); st[k+' n']+=1; st[k+' exact']+= o[1][0]==R and o[1][1]==X
            o=res['X',sg]
            k='%s/%s X%+d'%(cl,yc,sg); st[k+' n']+=1; st[k+' exact']+= o[2]==R and o[1][0]==X
for k in sorted(st): print(k, st[k])
