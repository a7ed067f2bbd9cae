from common import *
S = lambda x,i,r=1.0,y=0,z=0: SimpleSphere(Vec3(x,y,z),r,i)
tp = lambda it: [tuple(x) for x in it]
bb = BoundingBox(Vec3(-10,-10,-10),Vec3(10,10,10))
for circ in ([False,False,False],[True,False,False],[False,True,False]):
    for (xa, xb) in [(-9.5, 9.5), (-9.0, 9.0), (-9.0, 8.99), (-10.0, 9.0), (-11, 10.5), (-10.5, 11)]:
        A = [S(xa,0,r=0.5), S(xb,1,r=0.5)]
        n = SimpleSphereNeighbours(0.0, bb, circ)
        print(circ, (xa,xb), tp(n.getNeighbours(A)))
T("SimpleSphereNeighbours(0.0, bb, [True])", dict(globals()))
T("SimpleSphereNeighbours(0.0, bb, (True,False,False))", dict(globals()))
T("SimpleSphereNeighbours(0.0, bb, [1,0,0])", dict(globals()))
T("SimpleSphereNeighbours(maxDist=0.1, bBox=bb, circDimList=[False,False,False])", dict(globals()))
# spheres outside the bBox, not circular
n = SimpleSphereNeighbours(0.0, BoundingBox(Vec3(0,0,0),Vec3(1,1,1)))
print("outside bbox:", tp(n.getNeighbours([S(50,0), S(52,1), S(-30,2), S(-32,3)])))
# duplicate within a call
n = SimpleSphereNeighbours(0.0)
print("dup ids in call:", tp(n.getNeighbours([S(0,0), S(2,1), S(0,0), S(2,1)])), n.getNumIdPairs(), n.getNumSpheres())
# return vector of second call sorted?
n = SimpleSphereNeighbours(0.0)
A = [S(0,50), S(2,40)]
n.getNeighbours(A)
B = [S(4,3), S(-2, 45), S(6, 1)]
print("second call:", tp(n.getNeighbours(B)), "all:", tp(n))
