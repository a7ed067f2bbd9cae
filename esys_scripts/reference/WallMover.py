# Helper module for runnable_wall.py (a deck's own module, imported from the deck's folder):
# a Runnable that moves a wall by a fixed increment every time step, like ESyS's WallLoader.
from esys.lsm import *
from esys.lsm.util import *


class WallMover(Runnable):
    def __init__(self, sim, wallName, velocity, startTime=0):
        Runnable.__init__(self)
        self.sim = sim
        self.wallName = wallName
        self.velocity = velocity
        self.startTime = startTime
        self.dt = self.sim.getTimeStepSize()

    def run(self):
        if self.sim.getTimeStep() >= self.startTime:
            d = Vec3(self.velocity[0] * self.dt, self.velocity[1] * self.dt, self.velocity[2] * self.dt)
            self.sim.moveWallBy(self.wallName, d)
