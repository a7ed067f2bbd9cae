LSMGeometry 1.2
BoundingBox -2 -2 -2 2 2 2
PeriodicBoundaries 0 0 0
Dimension 3D
BeginParticles
Simple
2
0.0 0.0 0.0 0.5 0 1
1.0 0.0 0.0 nan 1 1
EndParticles
