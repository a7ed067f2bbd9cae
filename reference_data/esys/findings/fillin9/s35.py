"""the 6 cases: exact discriminants of other quadratics (zero?)"""
from fractions import Fraction as F
cases=[((-0.625, 1.25, -0.15625, 1.875, 0.3125, 0.46875),'+'),((-0.21875, 0.96875, -0.375, 0.46875, 0.59375, 0.3125),'+'),
((0.671875, 0.859375, 0.359375, 1.859375, 0.703125, 1.265625),'-'),((0.6875, 1.78125, 0.84375, 1.3125, 0.5625, 0.25),'-'),
((0.234375, 0.828125, 0.515625, 1.140625, 0.296875, 0.265625),'+'),((-0.40625, 1.296875, -0.34375, 1.390625, 0.265625, 0.296875),'+')]
for c,okside in cases:
    u1,v1,u2,v2,r1,r2=map(F,c)
    kk=(v2+r2)-(v1+r1); du=u2-u1
    e0=((u2**2+v2**2)-(u1**2+v1**2)-r2**2+r1**2)/2
    out={}
    for i,(u,v,r) in enumerate(((u1,v1,r1),(u2,v2,r2)),1):
        # x-quadratic (y = Y0 + Y1 x)
        Y0=e0/kk; Y1=-du/kk
        A=1+Y1*Y1-Y1*Y1; B=2*(-u+(Y0-v)*Y1)-2*(Y0+r)*Y1; C=u*u+(Y0-v)**2-(Y0+r)**2
        out['xq%d'%i]=B*B-4*A*C
        # y-quadratic (x = X0 + X1 y)
        if du:
            X0=e0/du; X1=-kk/du
            A=X1*X1+1-1; B=2*((X0-u)*X1-v)-2*r; C=(X0-u)**2+v*v-r*r
            out['yq%d'%i]=B*B-4*A*C
    # two parabolas: y = ((x-u_i)^2 + v_i^2 - r_i^2)/(2k_i), equate -> quadratic in x
    k1=v1+r1; k2=v2+r2
    A=k2-k1; B=-2*(k2*u1-k1*u2); C=k2*(u1*u1+v1*v1-r1*r1)-k1*(u2*u2+v2*v2-r2*r2)
    out['par']=B*B-4*A*C
    print(okside, {k:float(v) for k,v in out.items()})
