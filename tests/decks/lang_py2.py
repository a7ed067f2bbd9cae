# A legacy deck: Python 2 print statements and tab indentation (mixed with spaces),
# which CPython 3 rejects but ESyS-era decks contain.
from esys.lsm import *
from esys.lsm.util import *
porosity = 0.4321
print "Porosity: ", porosity
print "a", 1, 2.5,
print "same line"
print
for i in range(2):
	if i == 0:
		print "tab", i
	else:
	        print "tab+spaces", i
v = Vec3(1.0, 2.0, 3.0)
print v, v[2], v.norm()
print "%d items" % 3
