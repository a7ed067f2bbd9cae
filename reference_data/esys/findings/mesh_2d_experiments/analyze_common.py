import ast, math, sys
S = ast.literal_eval(open(sys.argv[1]).read())
obs = {}
for line in open(sys.argv[2]):
    if line.startswith("t "):
        obs[int(line.split()[3])] = list(ast.literal_eval(line.split(" v ")[1].split(" x ")[0]))
P = [list(n[1]) for n in S["nodes"]]; K = S["K"]
def sub(a,b): return [a[0]-b[0], a[1]-b[1], a[2]-b[2]]
def add(a,b): return [a[0]+b[0], a[1]+b[1], a[2]+b[2]]
def mul(a,s): return [a[0]*s, a[1]*s, a[2]*s]
def div(a,s): return [a[0]/s, a[1]/s, a[2]/s]
def dot(a,b): return a[0]*b[0]+a[1]*b[1]+a[2]*b[2]
def cross(a,b): return [a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0]]
def norm(a): return math.sqrt(dot(a,a))
cands_radial = {}
for dn in ["sqrt", "sqrtsum"]:
    def mk(dn):
        def dist(D): return math.sqrt(dot(D, D)) if dn == "sqrt" else math.sqrt(D[0]*D[0]+D[1]*D[1]+D[2]*D[2])
        return dist
    dist = mk(dn)
    cands_radial[dn+" D*(K*R*(R-d)/d)"] = lambda D, R, dist=dist: mul(D, K*R*(R-dist(D))/dist(D))
    cands_radial[dn+" D/d*(K*R*(R-d))"] = lambda D, R, dist=dist: mul(div(D, dist(D)), K*R*(R-dist(D)))
    cands_radial[dn+" D*(1/d)*(K*R*(R-d))"] = lambda D, R, dist=dist: mul(mul(D, 1/dist(D)), K*R*(R-dist(D)))
    cands_radial[dn+" D*(K*R*(R-d))/d"] = lambda D, R, dist=dist: div(mul(D, K*R*(R-dist(D))), dist(D))
    cands_radial[dn+" -(D/d)*(K*R*(d-R))"] = lambda D, R, dist=dist: mul(div(D, dist(D)), -(K*R*(dist(D)-R)))
    cands_radial[dn+" D/d*(K*R)*(R-d)"] = lambda D, R, dist=dist: mul(mul(div(D, dist(D)), K*R), R-dist(D))
    cands_radial[dn+" D/d*(K*(R-d)*R)"] = lambda D, R, dist=dist: mul(div(D, dist(D)), K*(R-dist(D))*R)
    cands_radial[dn+" D/d*((R-d)*K*R)"] = lambda D, R, dist=dist: mul(div(D, dist(D)), (R-dist(D))*K*R)
    cands_radial[dn+" D*(K*R*(R/d-1))"] = lambda D, R, dist=dist: mul(D, K*R*(R/dist(D)-1))
    cands_radial[dn+" D*(K*R*(R-d))*(1/d)"] = lambda D, R, dist=dist: mul(mul(D, K*R*(R-dist(D))), 1/dist(D))
    cands_radial[dn+" D*((R-d)/d)*K*R"] = lambda D, R, dist=dist: mul(mul(mul(D, (R-dist(D))/dist(D)), K), R)
    cands_radial[dn+" D*((K*R)*(R-d)/d)"] = lambda D, R, dist=dist: mul(D, (K*R)*((R-dist(D))/dist(D)))
