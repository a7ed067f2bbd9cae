"""the 6 D-dependent failures: final9 intermediates in the failing orientation"""
import math, sys
sys.path.insert(0,'../fillin')
from oracle import fillinwp2
src=open('final9.py').read().replace("    qa = dot(V1, V1) - R1*R1","    qa = dot(V1, V1) - R1*R1\n    DBG.update(dict(c=c,O=O,P1=P1,P2=P2,e0=e0,A=A,V0=V0,V1=V1,R0=R0,R1=R1,S=S))")
src=src.replace("        s = math.sqrt(d); zs","        DBG.update(dict(qa=qa,qb=qb,qc=qc,d=d)); s = math.sqrt(d); zs")
g={'DBG':{}}; exec(src,g)
cases=[(-0.625, 1.25, -0.15625, 1.875, 0.3125, 0.46875),(-0.21875, 0.96875, -0.375, 0.46875, 0.59375, 0.3125),
(0.671875, 0.859375, 0.359375, 1.859375, 0.703125, 1.265625),(0.6875, 1.78125, 0.84375, 1.3125, 0.5625, 0.25),
(0.234375, 0.828125, 0.515625, 1.140625, 0.296875, 0.265625),(-0.40625, 1.296875, -0.34375, 1.390625, 0.265625, 0.296875)]
for u1,v1,u2,v2,r1,r2 in cases:
    for sg in (1.0,-1.0):
        lib=fillinwp2([u1,v1,0],[u2,v2,0],[0,0,0],[sg,0,0],r1,r2)
        g['DBG'].clear(); m=g['fillinwp2d']([u1,v1],[u2,v2],[0.0,0.0],[sg,0.0],r1,r2)
        if not lib[0]:
            D=g['DBG']; s=math.sqrt(D['d']); zs=[(-D['qb']-s)/(2*D['qa']),(-D['qb']+s)/(2*D['qa'])]
            print('fail D%+d c %.4f P1 %s P2 %s A %s V0 %s V1 %s qa %r qb %r qc %r d %r roots %s r %s'%(sg,D['c'],D['P1'],D['P2'],D['A'],D['V0'],D['V1'],D['qa'],D['qb'],D['qc'],D['d'],zs,[D['R0']+D['R1']*z for z in zs]))
