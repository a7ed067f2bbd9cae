"""the 6 exact-answer cases whose decision depends on D's sign: does model9 reproduce the decisions?"""
import sys; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
from model9 import wp2
cases=[(-0.625, 1.25, -0.15625, 1.875, 0.3125, 0.46875),(-0.21875, 0.96875, -0.375, 0.46875, 0.59375, 0.3125),
(0.671875, 0.859375, 0.359375, 1.859375, 0.703125, 1.265625),(0.6875, 1.78125, 0.84375, 1.3125, 0.5625, 0.25),
(0.234375, 0.828125, 0.515625, 1.140625, 0.296875, 0.265625),(-0.40625, 1.296875, -0.34375, 1.390625, 0.265625, 0.296875)]
for u1,v1,u2,v2,r1,r2 in cases:
    row=[]
    for sg in (1.0,-1.0):
        lib=fillinwp2([u1,v1,0],[u2,v2,0],[0,0,0],[sg,0,0],r1,r2)
        m=wp2([u1,v1],[u2,v2],[0.0,0.0],[sg,0.0],r1,r2,1,1)
        m0=wp2([u1,v1],[u2,v2],[0.0,0.0],[sg,0.0],r1,r2,0,1)
        row.append('D%+d lib %s model9 %s (c=0: %s)%s'%(sg,lib[0],m is not None,m0 is not None, '' if not (lib[0] and m) else ' bits %s'%(m[1]==lib[2] and m[0][0]==lib[1][0])))
    print(' | '.join(row))
