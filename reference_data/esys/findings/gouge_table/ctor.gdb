set pagination off
set breakpoint pending on
set confirm off
python
import gdb, struct
def mem(a, n): return bytes(gdb.selected_inferior().read_memory(a, n))
def reg(n): return int(gdb.selected_frame().read_register(n))
def xmm(i): return float(gdb.selected_frame().read_register('xmm%d' % i)['v2_double'][0])
class B(gdb.Breakpoint):
    def stop(self):
        bb = struct.unpack('7d', mem(reg('rsi'), 56))[1:]
        print("CTOR %r sp %r border %r" % (list(bb), xmm(0), xmm(1)), flush=True)
        return False
B('esys::lsm::CircularNeighbourTable<esys::lsm::SimpleSpherePy>::CircularNeighbourTable', internal=True)
end
run
