LSMGeometry 1.2
BoundingBox -0.01 -0.01 -0.01 0.01 0.01 0.01
PeriodicBoundaries 0 0 0
Dimension 3D
BeginParticles
Simple
2
0 0 0 0.001 0 2
0 0.001 0.00174205080757 0.001 1 2
EndParticles
BeginConnect
0
EndConnect
