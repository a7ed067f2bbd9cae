D='/work/main/reference_data/esys/findings/fillin/'
def load(name):
    rows=[]
    for line in open(D+name+'_vectors.txt'):
        if line.startswith('#'): continue
        f=line.split(); kind=f[0]; v=[float.fromhex(x) for x in f[1:]]
        # inputs, ok, outputs (4)
        ok=int(f[-5]); inp=[float.fromhex(x) for x in f[1:-5]]; out=[float.fromhex(x) for x in f[-4:]]
        rows.append((kind,inp,ok,out))
    return rows
