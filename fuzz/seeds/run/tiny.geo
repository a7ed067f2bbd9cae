LSMGeometry 1.2
BoundingBox -0.004 -0.004 -0.004 0.006 0.006 0.006
PeriodicBoundaries 0 0 0
Dimension 3D
BeginParticles
Simple
4
0.0 0.0 0.0 0.001 0 1
0.0021 0.0 0.0 0.001 1 1
0.0 0.0021 0.0 0.001 2 2
0.0021 0.0021 0.0 0.0009 3 2
EndParticles
BeginConnect
0
EndConnect
