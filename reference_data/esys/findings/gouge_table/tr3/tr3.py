# gdb python: tr2.py (fitters, sep, solvers, validity, neighbour queries) for GougeConfig, with the
# grain packer's instantiation (RandomBoxPacker<RndGrainGenPy, PackerWrap>) hooked as well
import gdb, os
HERE = os.path.dirname(os.path.abspath(__file__))
__file__ = os.path.join(HERE, '..', '..', 'packer_fitters2', 'tr2.py'); exec(open(__file__).read())
PFX = PFX.replace('esys::lsm::RndRadiusGen<esys::lsm::SimpleSpherePy>', 'esys::lsm::RndGrainGenPy')
for k in ['MoveToSurfaceFitter', 'ThreeDSphereFitter', 'ThreeDPlaneSphereFitter']:
    FitBP(k)
ValBP('esys::lsm::RandomBoxPacker<esys::lsm::RndGrainGenPy, esys::lsm::PackerWrap>::particleIsValid', internal=True)
