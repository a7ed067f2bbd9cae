from base import *
rr=[0.2]*4
for (j,k) in ((2,0),(3,0),(3,2),(1,0)):
    for m in (1.0,1.25,1.7):
        print(j,k,m,[ (lambda o:(o[0],o[1][0].hex(),o[2].hex()))(run(j,k,m*2.0**-e,rs=rr)) for e in (60,100,400)])
    print(j,k,'zero',run(j,k,0.0,rs=rr))
