LSMGeometry 1.2
BoundingBox -2 -2 -2 2 2 2
PeriodicBoundaries 0 0 0
Dimension 3D
BeginParticles
Simple
1000000000000000000
0.0 0.0 0.0 0.5 0 1
1.0 0.0 0.0 0.5 1 1
EndParticles
