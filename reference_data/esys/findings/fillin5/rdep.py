from common import *
C=gen(200,1)
same=0
for ps,rs,o in C:
    o2=fillin3(*ps,*[rs[0]*1.37]*4)
    same+=o2[1]==o[1]
print('centre same when common r scaled',same,len(C))
