from common import *
for cls in ('HollowBox','SolidBox'):
    print("=====", cls)
    C = globals()[cls]
    T(cls+".__doc__"); T(cls+".__init__.__doc__"); T(cls+".intersects.__doc__")
    b = T(cls+"(Vec3(0,0,0), Vec3(10,10,10))")
    g = dict(globals(), b=b, C=C)
    T("str(b)", g); T("str(b.getMinPt())", g); T("str(b.getMaxPt())", g); T("str(b.getCentre())", g); T("str(b.getSize())", g)
    T("str(C())", g); T("str(C(BoundingBox(Vec3(1,1,1),Vec3(2,2,2))))", g); T("str(C(b))", g)
    T("str(C(Vec3(10,10,10), Vec3(0,0,0)))", g)
    T("b.intersects()", g)
    T("b.intersects(1)", g)
    for s in ["SimpleSphere(Vec3(5,5,5), 1.0)", "SimpleSphere(Vec3(0.5,5,5), 1.0)", "SimpleSphere(Vec3(1.0,5,5), 1.0)", "SimpleSphere(Vec3(1.0000001,5,5), 1.0)",
              "SimpleSphere(Vec3(-1.0,5,5), 1.0)", "SimpleSphere(Vec3(-1.0000001,5,5), 1.0)", "SimpleSphere(Vec3(-0.5,5,5), 1.0)", "SimpleSphere(Vec3(20,20,20), 1.0)",
              "SimpleSphere(Vec3(-0.5,-0.5,-0.5), 1.0)", "SimpleSphere(Vec3(-0.7,-0.7,-0.7), 1.0)", "SimpleSphere(Vec3(-0.5,-0.5,5), 1.0)", "SimpleSphere(Vec3(-0.71,-0.71,5), 1.0)",
              "SimpleSphere(Vec3(5,5,5), 6.0)", "SimpleSphere(Vec3(5,5,5), 5.0)", "SimpleSphere(Vec3(5,5,5), 4.999)", "SimpleSphere(Vec3(5,5,9), 0.999)", "SimpleSphere(Vec3(5,5,9), 1.0)", "SimpleSphere(Vec3(5,5,9), 1.001)"]:
        T("b.intersects(%s)" % s, g)
    T("b.intersectsWith(Vec3(5,5,5))", g)
    T("b.intersectsWith(Vec3(10,10,10))", g)
    T("b.intersectsWith(Vec3(11,10,10))", g)
    T("b.intersectsWith(BoundingBox(Vec3(9,9,9),Vec3(12,12,12)))", g)
    T("b.intersectsWith(SimpleSphere(Vec3(5,5,5), 1.0))", g)
    T("b == "+cls+"(Vec3(0,0,0), Vec3(10,10,10))", g)
    T("b == BoundingBox(Vec3(0,0,0), Vec3(10,10,10))", g)
    T("b.intersects(HexagBlock([1,1,1],0.5))", g)
    T("b.intersects(BoundingSphere(Vec3(5,5,5),1))", g)
T("BoundingBox.intersectsWith.__doc__")
T("BoundingBox(Vec3(0,0,0),Vec3(1,1,1)).intersectsWith()")
